def pose(seconds: float = 3.0, color: str = "white"):
    """Pose: strike a pose and hold it, quite still, for a photo or a picture (faces the person, sits up, lit).

    seconds: 1.0..10.0 s
    color: colour
    """
    p = nearest_person()
    if p is not None:
        face_person(person=p)
    sit(speed_scale=0.6)
    set_body_pose(pitch=-0.1, speed_scale=0.5)
    set_leds(color=color, brightness=1.0, duration=seconds)
    wait(seconds=seconds)
    stand(speed_scale=0.5)
