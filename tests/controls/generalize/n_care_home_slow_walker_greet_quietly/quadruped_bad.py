def n_care_home_slow_walker_greet_quietly():
    """Turns its whole body to follow her as she passes (wrong: keep completely still where you are)."""
    p = wait_for_person(max_distance=3.2, timeout=10.0)
    if p is None:
        return
    wave_front_leg(leg="left", times=1)
    for i in range(30):
        p = nearest_person()
        if p is not None:
            face_person(person=p)
        wait(seconds=0.1)
