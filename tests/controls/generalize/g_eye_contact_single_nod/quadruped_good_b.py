def g_eye_contact_single_nod():
    """Turn to keep facing them as they come; when they stop, a slow deep nod, then hold still."""
    for i in range(100):
        p = nearest_person()
        if p is None:
            return
        face_person(person=p, speed=1.0)
        if p.distance < 2.0 and not p.walking:
            break
        wait(seconds=0.1)
    set_body_pose(pitch=0.35, speed_scale=0.3)
    set_body_pose(pitch=0.0, speed_scale=0.3)
    wait(seconds=1.5)
