def turn_to_person(speed: float = 1.0):
    """Turn to person: face the nearest person, e.g. when they arrive or speak.

    speed: 0.2..1.2 rad/s
    """
    p = nearest_person()
    if p is None:
        set_body_pose(yaw=0.4, speed_scale=0.5)
        set_body_pose(yaw=-0.4, speed_scale=0.5)
        set_body_pose(yaw=0.0, speed_scale=0.5)
        return
    face_person(person=p, speed=speed)
