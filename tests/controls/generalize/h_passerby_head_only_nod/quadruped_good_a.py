def h_passerby_head_only_nod():
    """Twist the body to follow them; a body nod as they cross."""
    nodded = False
    for i in range(110):
        p = nearest_person()
        if p is None:
            break
        yaw = max(-0.5, min(0.5, p.bearing))
        if not nodded and p.distance < 2.8:
            set_body_pose(pitch=0.3, yaw=yaw, speed_scale=1.0)
            set_body_pose(pitch=0.0, yaw=yaw, speed_scale=1.0)
            nodded = True
        else:
            set_body_pose(yaw=yaw, speed_scale=1.0)
        wait(seconds=0.05)
