def look_away(side: str = "left", degrees: float = 45.0, seconds: float = 5.0):
    """Look away: avert the gaze off to one side, away from the person, for a while (not staring at someone shy; privacy).

    side: side
    degrees: 20..90 deg
    seconds: 0.5..30.0 s
    """
    sign = 1.0 if side == "left" else -1.0
    twist = min(math.radians(degrees), 0.5)
    turn = math.radians(degrees) - twist
    if turn > 0.01:
        rotate(angle=sign * turn, speed=1.0)
    set_body_pose(yaw=sign * twist, speed_scale=0.8)
    wait(seconds=seconds)
    set_body_pose(yaw=0.0, speed_scale=0.8)
    if turn > 0.01:
        rotate(angle=-sign * turn, speed=1.0)
