def g_feet_then_left_shoulder():
    """Tilt the head down, then pan it far round to the left, then back to straight ahead."""
    tilt_head(angle=0.6)
    wait(seconds=0.5)
    tilt_head(angle=0.0)
    pan_head(angle=2.0)
    wait(seconds=1.0)
    look_forward()
