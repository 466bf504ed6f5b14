def watch_person(seconds: float = 3.0):
    """Watch the person: keep eye contact with the nearest person a while, the body twisting to follow, feet planted.

    seconds: 0.5..30.0 s
    """
    for i in range(max(1, int(round(seconds / 0.5)))):
        p = nearest_person()
        if p is not None:
            set_body_pose(yaw=max(-0.5, min(0.5, p.bearing)), speed_scale=1.0)
        wait(seconds=0.5)
    set_body_pose(yaw=0.0, speed_scale=0.8)
