def b_birthday_passerby(near: float = 3.2, waves: int = 3):
    """When the person is close, face them, play a happy sound and wave a front leg at them."""
    p = wait_for_person(max_distance=near, timeout=10.0)
    if p is None:
        return
    face_person(p, speed=1.2)
    play_sound(sound="happy")
    wave_front_leg(leg="left", times=waves)
    p = nearest_person()
    if p is not None:
        face_person(p, speed=1.2)
