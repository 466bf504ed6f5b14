def look_ahead(speed_scale: float = 0.6):
    """Look ahead: bring the body level and square again, looking straight forward (after looking up, down or aside).

    speed_scale: 0.1..1.0
    """
    set_body_pose(pitch=0.0, yaw=0.0, roll=0.0, speed_scale=speed_scale)
