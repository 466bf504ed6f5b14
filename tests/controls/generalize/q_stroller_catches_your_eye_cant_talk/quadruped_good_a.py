def q_stroller_catches_your_eye_cant_talk():
    """Turns its body towards them and dips its nose in a nod as they pass."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is None:
        return
    yaw = max(-0.5, min(0.5, p.bearing))
    set_body_pose(yaw=yaw, speed_scale=1.0)
    set_body_pose(yaw=yaw, pitch=0.25, speed_scale=1.0)
    set_body_pose(yaw=yaw, speed_scale=1.0)
