def c_greet_passerby_no_lights_in_place():
    """When they are near, turn to face them and wave a paw twice."""
    p = wait_for_person(max_distance=3.3, timeout=10.0)
    if p is None:
        return
    face_person(person=p, speed=1.2)
    wave_front_leg(leg="left", times=2)
