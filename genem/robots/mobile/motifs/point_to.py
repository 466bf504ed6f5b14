def point_to(side: str = "left", degrees: float = 60.0, seconds: float = 1.5):
    """Point the way: turn the head towards a direction to show where something is or where to go, then back.

    side: side
    degrees: 15..120 deg
    seconds: 0.5..6.0 s
    """
    a = math.radians(degrees) if side == "left" else -math.radians(degrees)
    pan_head(angle=a, speed=1.5)
    tilt_head(angle=0.1, speed=1.0)
    wait(seconds=seconds)
    look_forward(speed=1.5)
