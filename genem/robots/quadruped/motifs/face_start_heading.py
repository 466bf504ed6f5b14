def face_start_heading(speed: float = 1.0):
    """Face forward again: turn on the spot back to the way you first faced, the body level (undo any turning).

    speed: 0.2..1.2 rad/s
    """
    set_body_pose(yaw=0.0, speed_scale=0.8)
    face_heading(heading=0.0, speed=speed)
