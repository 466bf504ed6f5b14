def u_photo_studio_profile_shot():
    """Walks to the photographer and turns side-on to its left."""
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.2)
    rotate(angle=1.57)
