def s_ski_lodge_boots_watch_then_ahead():
    """Follows them with its head while they are near, then looks straight ahead."""
    for i in range(45):
        p = nearest_person()
        if p is not None and p.distance < 4.0:
            look_at_person(person=p)
        wait(seconds=0.1)
    look_forward()
