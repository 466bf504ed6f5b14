def e_listen_nod_no_sound(every_s: float = 3.0, nods: int = 3):
    """Once they start, a small nod every few seconds, eyes on them."""
    listen(timeout=5.0)
    for i in range(nods):
        p = nearest_person()
        if p is None:
            return
        look_at_person(person=p, speed=1.5)
        tilt_head(angle=0.3, speed=1.2)
        tilt_head(angle=0.0, speed=1.2)
        wait(seconds=every_s)
