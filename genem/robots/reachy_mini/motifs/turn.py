def turn(side: str = "left", degrees: float = 90.0, seconds: float = 1.0):
    """Turn: swivel the body in place to the left or right by an angle (within its reach of 160 deg each way).

    side: side
    degrees: 1..160 deg
    seconds: 0.2..5.0 s
    """
    sign = 1.0 if side == "left" else -1.0
    turn_body(angle=sign * math.radians(degrees), duration=seconds)
