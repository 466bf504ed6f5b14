def bow(depth: float = 0.7, hold_s: float = 1.0, speed: float = 0.8):
    """Bow: thank someone, apologise humbly, show respect or humility (the head lowers slowly, holds, and rises).

    depth: 0.3..0.8 rad
    hold_s: 0.0..5.0 s
    speed: 0.2..3.0 rad/s
    """
    look_forward(speed=1.5)
    tilt_head(angle=depth, speed=speed)
    wait(seconds=hold_s)
    tilt_head(angle=0.0, speed=speed)
