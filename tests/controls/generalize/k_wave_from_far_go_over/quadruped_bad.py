def wait_for_wave(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def k_wave_from_far_go_over():
    """Waves its paw but never goes over (wrong: go over)."""
    p = wait_for_wave()
    if p is None:
        return
    face_person(person=p)
    wave_front_leg(leg="right", times=2)
