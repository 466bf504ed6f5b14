def go_to_spot(forward: float = 1.0, left: float = 0.0, speed: float = 0.4):
    """Go to a spot: drive to a point so far ahead and to the left (negative: behind, right), then face as before.

    forward: -3.0..3.0 m
    left: -3.0..3.0 m
    speed: 0.1..0.8 m/s
    """
    angle = math.atan2(left, forward) if abs(forward) + abs(left) > 0.01 else 0.0
    rotate(angle=angle, speed=1.0)
    move_forward(distance=math.hypot(forward, left), speed=speed)
    rotate(angle=-angle, speed=1.0)
