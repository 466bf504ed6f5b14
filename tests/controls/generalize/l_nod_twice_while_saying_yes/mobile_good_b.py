def l_nod_twice_while_saying_yes(depth: float = 0.35):
    """Speech in the background; a short beat, then two brisk nods, then wait for the words to end."""
    say(text="Yes, yes, I hear you!", wait=False)
    wait(seconds=0.2)
    tilt_head(angle=depth, speed=2.0)
    tilt_head(angle=0.0, speed=2.0)
    tilt_head(angle=depth, speed=2.0)
    look_forward(speed=2.0)
    wait(seconds=1.0)
