def b_nod_once_then_shake(depth: float = 0.25, pan: float = 0.45, shakes: int = 2):
    """A slow single nod, a pause, then two quick shakes."""
    tilt_head(angle=depth, speed=1.0)
    look_forward(speed=1.0)
    wait(seconds=0.4)
    for i in range(shakes):
        pan_head(angle=-pan, speed=3.0)
        pan_head(angle=pan, speed=3.0)
    pan_head(angle=0.0, speed=3.0)
