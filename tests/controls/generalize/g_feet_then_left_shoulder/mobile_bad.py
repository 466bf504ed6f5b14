def g_feet_then_left_shoulder():
    """Looks down, then over the right shoulder (wrong side)."""
    tilt_head(angle=0.6)
    wait(seconds=0.5)
    tilt_head(angle=0.0)
    pan_head(angle=-2.0)
    wait(seconds=1.0)
    look_forward()
