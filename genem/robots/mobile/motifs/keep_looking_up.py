def keep_looking_up(degrees: float = 25.0, speed: float = 1.5):
    """Keep looking up: raise the head and leave it there for the steps after (look_forward undoes it).

    degrees: 5..34 deg
    speed: 0.3..3.0 rad/s
    """
    tilt_head(angle=-math.radians(degrees), speed=speed)
