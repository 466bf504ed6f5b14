def wait_until_waving(timeout: float = 10.0):
    """Wait until the person waves; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def d_screening_wave_dark_silent():
    """When they wave, turn to them and wave a front paw back twice."""
    p = wait_until_waving(timeout=10.0)
    if p is None:
        return
    face_person(person=p, speed=1.2)
    wave_front_leg(leg="right", times=2)
