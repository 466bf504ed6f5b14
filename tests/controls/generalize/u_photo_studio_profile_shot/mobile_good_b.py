def u_photo_studio_profile_shot():
    """Drives over, turns its right side to them and looks at the camera with its head."""
    p = nearest_person()
    if p is None:
        return
    face_person(person=p)
    move_forward(distance=1.6)
    rotate(angle=-1.5)
    q = nearest_person()
    if q is not None:
        look_at_person(person=q)
    wait(seconds=2.0)
