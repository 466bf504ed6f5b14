def look_around(degrees: float = 45.0, pause_s: float = 0.8):
    """Look around: scan left, then right, to search or take in the surroundings.

    degrees: 10..90 deg
    pause_s: 0.0..5.0 s
    """
    twist = min(math.radians(degrees), 0.5)
    turn = math.radians(degrees) - twist
    if turn > 0.01:
        rotate(angle=turn, speed=1.0)
    set_body_pose(yaw=twist, speed_scale=0.6)
    wait(seconds=pause_s)
    if turn > 0.01:
        rotate(angle=-2 * turn, speed=1.0)
    set_body_pose(yaw=-twist, speed_scale=0.6)
    wait(seconds=pause_s)
    set_body_pose(yaw=0.0, speed_scale=0.6)
    if turn > 0.01:
        rotate(angle=turn, speed=1.0)
