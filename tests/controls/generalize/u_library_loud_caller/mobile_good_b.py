def u_library_loud_caller():
    """A nod to say it's coming, drives over, then whispers a reminder to speak quietly."""
    p = nearest_person()
    if p is None:
        return
    face_person(person=p)
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
    move_forward(distance=2.0)
    q = nearest_person()
    if q is not None:
        look_at_person(person=q)
    say(text="I'm here. Just a gentle reminder to speak quietly in the library.")
