def h_passerby_head_only_nod():
    """Follows them with the body but never nods (wrong: a nod was asked for)."""
    for i in range(110):
        p = nearest_person()
        if p is None:
            break
        yaw = max(-0.5, min(0.5, p.bearing))
        set_body_pose(yaw=yaw, speed_scale=1.0)
        wait(seconds=0.05)
