def eye_contact(hold: float = 1.0):
    """Turn to face the nearest person and hold their gaze for a moment."""
    p = nearest_person()
    if p is None:
        return
    face_person(person=p)
    wait(seconds=hold)
