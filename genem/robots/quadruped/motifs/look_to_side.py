def look_to_side(side: str = "left", degrees: float = 30.0, seconds: float = 1.0):
    """Look to the side: turn to look well to one side (up to 90 degrees) and back, stepping round if need be.

    side: side
    degrees: 10..90 deg
    seconds: 0.0..10.0 s
    """
    sign = 1.0 if side == "left" else -1.0
    twist = min(math.radians(degrees), 0.5)
    turn = math.radians(degrees) - twist
    if turn > 0.01:
        rotate(angle=sign * turn, speed=1.2)
    set_body_pose(yaw=sign * twist, speed_scale=1.0)
    wait(seconds=seconds)
    set_body_pose(yaw=0.0, speed_scale=1.0)
    if turn > 0.01:
        rotate(angle=-sign * turn, speed=1.2)
