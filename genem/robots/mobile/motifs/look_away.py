def look_away(side: str = "left", degrees: float = 45.0, seconds: float = 5.0, speed: float = 1.0):
    """Look away: avert the gaze off to one side, away from the person, for a while (not staring at someone shy; privacy).

    side: side
    degrees: 20..90 deg
    seconds: 0.5..30.0 s
    speed: 0.3..2.0 rad/s
    """
    sign = 1.0 if side == "left" else -1.0
    pan_head(angle=sign * math.radians(degrees), speed=speed)
    wait(seconds=seconds)
    look_forward(speed=speed)
