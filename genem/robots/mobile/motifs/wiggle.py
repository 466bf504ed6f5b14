def wiggle(times: int = 4, degrees: float = 15.0, speed: float = 3.0):
    """Wiggle: waggle the head quickly from side to side, small and playful, for glee or excitement.

    times: 1..10
    degrees: 5.0..40.0 deg
    speed: 1.0..3.0 rad/s
    """
    a = math.radians(degrees)
    for i in range(times):
        pan_head(angle=a, speed=speed)
        pan_head(angle=-a, speed=speed)
    pan_head(angle=0.0, speed=speed)
