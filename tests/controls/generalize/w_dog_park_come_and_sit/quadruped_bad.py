def w_dog_park_come_and_sit():
    """Walks over but stays standing (wrong: it never sits)."""
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.0)
    face_person(person=p)
