def droop(depth: float = 0.6, seconds: float = 2.0):
    """Droop: look sad, tired or disappointed (the head sinks slowly over the given time and stays down).

    depth: 0.3..0.8 rad
    seconds: 0.5..3.0 s
    """
    tilt_head(angle=depth, speed=depth / seconds)
