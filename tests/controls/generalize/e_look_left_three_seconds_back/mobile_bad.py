def e_look_left_three_seconds_back():
    """A quick glance left (wrong: held for only one second)."""
    pan_head(angle=0.9, speed=1.5)
    wait(seconds=1.0)
    look_forward(speed=1.5)
