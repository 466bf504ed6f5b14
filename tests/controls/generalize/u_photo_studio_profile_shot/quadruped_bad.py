def u_photo_studio_profile_shot():
    """Walks over and then turns right round (wrong: its back, not its side, is to them)."""
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.2)
    rotate(angle=3.14)
