def e_listen_nod_no_sound(every_s: float = 3.0, nods: int = 3):
    """Once they start, a small nod every few seconds, eyes on them."""
    listen(timeout=5.0)
    for i in range(nods):
        p = nearest_person()
        if p is None:
            return
        face_person(person=p, speed=1.0)
        set_body_pose(pitch=0.3, speed_scale=0.6)
        set_body_pose(pitch=0.0, speed_scale=0.6)
        wait(seconds=every_s)
