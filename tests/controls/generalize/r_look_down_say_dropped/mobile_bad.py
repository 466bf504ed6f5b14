def r_look_down_say_dropped():
    """Says it first and looks down at the floor afterwards (wrong: not while speaking)."""
    say(text="Hmm, I seem to have dropped something")
    tilt_head(angle=0.5)
    wait(seconds=1.0)
