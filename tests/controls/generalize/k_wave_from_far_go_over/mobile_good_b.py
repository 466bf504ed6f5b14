def wait_for_wave(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def k_wave_from_far_go_over():
    """Says hi, then drives to a spot short of where they waved and stays there when they walk on."""
    p = wait_for_wave()
    if p is None:
        return
    say(text="Hello! Coming over.", wait=False)
    navigate_to(x=p.x * 0.6, y=p.y * 0.6, speed=0.5)
    q = nearest_person()
    if q is not None:
        look_at_person(person=q)
    wait(seconds=1.0)
