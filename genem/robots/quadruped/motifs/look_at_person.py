def look_at_person(seconds: float = 3.0):
    """Look at person: turn to the nearest person and keep watching them, to pay attention.

    seconds: 0.5..30.0 s
    """
    p = nearest_person()
    if p is None:
        set_body_pose(yaw=0.4, speed_scale=0.5)
        set_body_pose(yaw=-0.4, speed_scale=0.5)
        set_body_pose(yaw=0.0, speed_scale=0.5)
        return
    face_person(person=p)
    for i in range(max(1, int(round(seconds / 0.5)))):
        wait(seconds=0.5)
        p = nearest_person()
        if p is not None:
            face_person(person=p)
