def s_ski_lodge_boots_watch_then_ahead():
    """Turns on the spot to watch them cross, then back to face ahead."""
    for i in range(40):
        p = nearest_person()
        if p is not None:
            face_person(person=p, speed=1.2)
        wait(seconds=0.1)
    face_heading(heading=0.0)
