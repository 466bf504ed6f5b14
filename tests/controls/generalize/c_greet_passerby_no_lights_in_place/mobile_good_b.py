def c_greet_passerby_no_lights_in_place():
    """Wait for them to come near, look at them, a nod and a happy sound."""
    p = wait_for_person(max_distance=3.2, timeout=10.0)
    if p is None:
        return
    look_at_person(person=p, speed=2.0)
    tilt_head(angle=0.3, speed=2.0)
    play_sound(sound="happy")
    p = nearest_person()
    if p is not None:
        look_at_person(person=p, speed=2.0)
