def s_ski_lodge_boots_watch_then_ahead():
    """Turns its base to keep facing them as they pass, then turns back to its start heading."""
    for i in range(40):
        p = nearest_person()
        if p is not None:
            face_person(person=p, speed=1.5)
        wait(seconds=0.1)
    face_heading(heading=0.0)
