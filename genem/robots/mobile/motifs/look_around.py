def look_around(times: int = 1, degrees: float = 60.0, speed: float = 1.2):
    """Look around: search, scan the room or show curiosity (the head turns left, then right, then ahead).

    times: 1..5
    degrees: 20..140 deg
    speed: 0.3..3.0 rad/s
    """
    angle = math.radians(degrees)
    for i in range(times):
        pan_head(angle=angle, speed=speed)
        wait(seconds=0.4)
        pan_head(angle=-angle, speed=speed)
        wait(seconds=0.4)
    look_forward(speed=speed)
