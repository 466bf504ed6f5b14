def u_photo_studio_profile_shot():
    """Faces them, walks up, then turns its right side to the camera and holds still."""
    p = nearest_person()
    if p is None:
        return
    face_person(person=p)
    walk(distance=1.8)
    rotate(angle=-1.6)
    wait(seconds=2.0)
