def u_photo_studio_profile_shot():
    """Goes to them and stays facing them (wrong: that is not a profile)."""
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.2)
    wait(seconds=2.0)
