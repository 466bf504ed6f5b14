def wait_for_wave(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def k_wave_from_far_go_over():
    """Once they wave: eye contact, over to them, and a hello."""
    p = wait_for_wave()
    if p is None:
        return
    look_at_person(person=p, speed=2.0)
    navigate_to_person(person=p, distance=1.2, timeout=3.0)
    say(text="Hi there! You waved?")
