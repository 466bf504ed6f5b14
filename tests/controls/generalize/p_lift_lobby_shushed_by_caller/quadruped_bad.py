def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None


def p_lift_lobby_shushed_by_caller():
    """A full-brightness green flash: far too bright."""
    p = wait_until_speaking()
    if p is None:
        return
    set_leds(color="green", brightness=1.0, duration=1.0)
    wait(seconds=8.0)
