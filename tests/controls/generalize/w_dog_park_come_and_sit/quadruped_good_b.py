def w_dog_park_come_and_sit():
    """A paw wave to say it's coming, walks up briskly, then sits slowly in front of him."""
    p = wait_for_person(max_distance=5.0, timeout=5.0)
    if p is None:
        return
    face_person(person=p)
    wave_front_leg(leg="right", times=1)
    navigate_to_person(person=p, distance=1.3, speed=0.8)
    face_person(person=p)
    sit(speed_scale=0.4)
    wait(seconds=1.0)
