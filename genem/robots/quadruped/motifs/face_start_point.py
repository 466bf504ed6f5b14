def face_start_point(speed: float = 1.0):
    """Face where you started: turn on the spot towards the spot where the behaviour began, the body level.

    speed: 0.2..1.2 rad/s
    """
    set_body_pose(yaw=0.0, speed_scale=0.8)
    face_point(x=0.0, y=0.0, speed=speed)
