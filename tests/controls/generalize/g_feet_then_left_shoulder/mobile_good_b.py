def g_feet_then_left_shoulder():
    """Look down, then turn the base a quarter left and the head further round, then undo both."""
    tilt_head(angle=0.5, speed=1.0)
    look_forward()
    rotate(angle=math.pi / 2)
    pan_head(angle=0.8)
    wait(seconds=0.8)
    pan_head(angle=0.0)
    rotate(angle=-math.pi / 2)
