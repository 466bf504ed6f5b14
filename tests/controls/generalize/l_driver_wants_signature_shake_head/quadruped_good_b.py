def l_driver_wants_signature_shake_head():
    """Once they are within 2 m, turns to face them, then shakes twice with its body."""
    p = wait_for_person(max_distance=2.0, timeout=10.0)
    if p is None:
        return
    face_person(person=p, speed=0.8)
    for i in range(2):
        set_body_pose(yaw=0.45, speed_scale=0.9)
        set_body_pose(yaw=-0.45, speed_scale=0.9)
    stand()
