def wait_until_waving(timeout: float = 10.0):
    """Wait until the person waves; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def d_screening_wave_dark_silent():
    """Turn to them, wave a paw and play a happy sound (wrong: a sound during the film)."""
    p = wait_until_waving(timeout=10.0)
    if p is None:
        return
    face_person(person=p, speed=1.2)
    play_sound(sound="happy")
    wave_front_leg(leg="right", times=2)
