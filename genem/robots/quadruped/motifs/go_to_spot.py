def go_to_spot(forward: float = 1.0, left: float = 0.0, speed: float = 0.4):
    """Go to a spot: step to a point so far ahead and to the left (negative: behind, right), without turning.

    forward: -3.0..3.0 m
    left: -3.0..3.0 m
    speed: 0.1..0.6 m/s
    """
    translate(forward=forward, left=left, speed=speed)
