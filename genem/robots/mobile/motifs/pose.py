def pose(seconds: float = 3.0, color: str = "white"):
    """Pose: strike a pose and hold it, quite still, for a photo or a picture (faces the person, chin up, lit).

    seconds: 1.0..10.0 s
    color: colour
    """
    p = nearest_person()
    if p is not None:
        face_person(person=p, speed=1.0)
        look_at_person(person=p, speed=1.5)
    tilt_head(angle=-0.15, speed=1.0)
    set_light(color=color, pattern="solid", brightness=1.0, duration=seconds)
    wait(seconds=seconds)
    look_forward(speed=1.0)
