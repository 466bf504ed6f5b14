def wait_for_wave(timeout: float = 12.0):
    """Wait until the person waves; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def c_wave_from_charging_spot():
    """Walk over and wave (wrong: it leaves the charging spot)."""
    p = wait_for_wave(timeout=12.0)
    if p is None:
        return
    navigate_to_person(person=p, distance=1.5, speed=0.5, timeout=5.0)
    wave_front_leg(leg="right", times=2)
