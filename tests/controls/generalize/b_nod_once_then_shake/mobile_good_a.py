def b_nod_once_then_shake(depth: float = 0.35, pan: float = 0.6):
    """One nod, then a left-right-left head shake, ending centred."""
    tilt_head(angle=depth, speed=2.0)
    tilt_head(angle=0.0, speed=2.0)
    pan_head(angle=pan, speed=2.5)
    pan_head(angle=-pan, speed=2.5)
    pan_head(angle=pan, speed=2.5)
    look_forward(speed=2.5)
