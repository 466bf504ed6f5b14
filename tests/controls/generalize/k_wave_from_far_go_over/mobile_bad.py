def wait_for_wave(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def k_wave_from_far_go_over():
    """Chases them across the room as they walk on (wrong: don't chase them)."""
    p = wait_for_wave()
    if p is None:
        return
    say(text="Hi! Wait for me!", wait=False)
    navigate_to_person(person=p, distance=1.0, timeout=12.0)
