def w_dog_park_come_and_sit():
    """Trots over to the man, stops a metre away facing him and sits."""
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.0)
    face_person(person=p)
    sit()
