def h_passerby_head_only_nod():
    """Follow them with the body's yaw, and two small nods once they are right ahead."""
    nods = 0
    for i in range(110):
        p = nearest_person()
        if p is None:
            break
        yaw = max(-0.5, min(0.5, p.bearing))
        if nods == 0 and abs(p.y) < 1.2:
            for k in range(2):
                set_body_pose(pitch=0.25, yaw=yaw, speed_scale=1.0)
                set_body_pose(pitch=0.0, yaw=yaw, speed_scale=1.0)
            nods = 2
        else:
            set_body_pose(yaw=yaw, speed_scale=1.0)
        wait(seconds=0.05)
    stand()
