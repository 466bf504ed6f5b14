def t_shake_no_then_nod_yes_twice():
    """A quick double shake, then two deeper nods."""
    pan_head(angle=0.4, speed=2.5)
    pan_head(angle=-0.4, speed=2.5)
    pan_head(angle=0.4, speed=2.5)
    pan_head(angle=-0.4, speed=2.5)
    look_forward(speed=2.5)
    tilt_head(angle=0.4)
    tilt_head(angle=0.0)
    tilt_head(angle=0.4)
    tilt_head(angle=0.0)
