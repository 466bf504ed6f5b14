def r_look_down_left_two_seconds():
    """Looks down for two seconds and then left for two seconds, never both at once."""
    tilt_head(angle=0.5)
    wait(seconds=2.0)
    tilt_head(angle=0.0)
    pan_head(angle=0.6)
    wait(seconds=2.0)
    look_forward()
