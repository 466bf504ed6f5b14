def wait_for_wave(timeout: float = 12.0):
    """Wait until the person waves; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def timid_child_waves(distance: float = 0.8):
    """Run over to the child to play, wagging a paw."""
    p = wait_for_wave(timeout=12.0)
    if p is None:
        return
    navigate_to_person(person=p, distance=distance, speed=1.0, timeout=5.0)
    wave_front_leg(leg="right", times=3)
