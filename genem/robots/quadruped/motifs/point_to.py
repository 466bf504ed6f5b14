def point_to(side: str = "left", degrees: float = 60.0, seconds: float = 1.5):
    """Point the way: turn to face a direction and point there with a front leg, to show where to go, then turn back.

    side: side
    degrees: 15..120 deg
    seconds: 0.5..6.0 s
    """
    a = math.radians(degrees) if side == "left" else -math.radians(degrees)
    rotate(angle=a, speed=1.0)
    raise_front_leg(leg=side, height=0.25)
    wait(seconds=seconds)
    lower_front_leg(leg=side)
    rotate(angle=-a, speed=1.0)
