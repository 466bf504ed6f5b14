def h_passerby_head_only_nod():
    """Track them with the head; one nod when they are closest."""
    nodded = False
    for i in range(110):
        p = nearest_person()
        if p is None:
            break
        look_at_person(person=p, speed=3.0)
        if not nodded and p.distance < 2.8:
            tilt_head(angle=0.3, speed=3.0)
            look_at_person(person=p, speed=3.0)
            nodded = True
        wait(seconds=0.1)
