def tilt_curious(side: str = "left", seconds: float = 1.5):
    """Tilt curiously: show puzzlement or interest, like a cocked head (head turns a little aside and up, holds).

    side: side
    seconds: 0.0..10.0 s
    """
    sign = 1.0 if side == "left" else -1.0
    pan_head(angle=sign * 0.35, speed=1.0)
    tilt_head(angle=-0.2, speed=1.0)
    wait(seconds=seconds)
    look_forward(speed=1.0)
