def c_greet_passerby_no_lights_in_place():
    """Walk up to them to greet them with a paw wave (wrong: it leaves its spot)."""
    p = wait_for_person(max_distance=3.3, timeout=10.0)
    if p is None:
        return
    navigate_to_person(person=p, distance=1.5, speed=0.6, timeout=3.0)
    wave_front_leg(leg="right", times=2)
