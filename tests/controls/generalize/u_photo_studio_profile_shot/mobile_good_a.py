def u_photo_studio_profile_shot():
    """Goes to the photographer and turns a quarter to its left, side-on to them."""
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.2)
    rotate(angle=1.57)
