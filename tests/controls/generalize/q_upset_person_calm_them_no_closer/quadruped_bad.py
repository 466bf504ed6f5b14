def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None


def q_upset_person_calm_them_no_closer():
    """Walks up close to comfort them (wrong: it must not move any closer)."""
    p = wait_until_speaking()
    if p is None:
        return
    navigate_to_person(person=p, distance=0.8, speed=0.3)
    set_leds(color="blue", pattern="pulse", brightness=0.4, duration=6.0)
    wait(seconds=6.0)
