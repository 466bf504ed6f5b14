def b_nod_once_then_shake(depth: float = 0.35, pan: float = 0.6):
    """Shake first, then nod (wrong order)."""
    pan_head(angle=pan, speed=2.5)
    pan_head(angle=-pan, speed=2.5)
    look_forward(speed=2.5)
    tilt_head(angle=depth, speed=2.0)
    tilt_head(angle=0.0, speed=2.0)
