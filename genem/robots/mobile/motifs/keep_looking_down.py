def keep_looking_down(degrees: float = 30.0, speed: float = 1.5):
    """Keep looking down: lower the head to the floor and leave it there for the steps after (look_forward undoes it).

    degrees: 5..45 deg
    speed: 0.3..3.0 rad/s
    """
    tilt_head(angle=math.radians(degrees), speed=speed)
