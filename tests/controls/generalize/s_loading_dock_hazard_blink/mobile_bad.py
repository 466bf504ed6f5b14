def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None


def s_loading_dock_hazard_blink():
    """Blinks yellow before setting off, then drives with the light off (wrong: the whole time)."""
    p = wait_until_speaking()
    if p is None:
        return
    set_light(color="yellow", pattern="blink", duration=1.5)
    wait(seconds=1.5)
    navigate_to_person(person=p, distance=1.0)
