def c_good_morning_in_orange(text: str = "Good morning, everyone!"):
    """A three-second orange pulse with the greeting spoken over it, looking up a little."""
    set_light(color="orange", pattern="pulse", duration=3.0)
    say(text=text, wait=False)
    tilt_head(angle=-0.1, speed=1.0)
    wait(seconds=1.5)
    look_forward(speed=1.0)
