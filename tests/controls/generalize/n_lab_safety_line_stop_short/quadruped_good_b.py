def n_lab_safety_line_stop_short():
    """Hears the call, turns to them, walks up to the line on the diagonal, then shakes its body."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is not None:
        face_person(person=p)
    walk(distance=0.95, speed=0.3)
    set_body_pose(yaw=0.35)
    set_body_pose(yaw=-0.35)
    stand()
