def q_stroller_catches_your_eye_cant_talk():
    """Once they come near, looks at them and gives a nod."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is None:
        return
    look_at_person(person=p, speed=2.0)
    tilt_head(angle=0.25, speed=1.5)
    look_at_person(person=p, speed=1.5)
