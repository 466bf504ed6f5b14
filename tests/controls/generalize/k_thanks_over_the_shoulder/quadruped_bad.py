def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def k_thanks_over_the_shoulder():
    """A paw wave and a green glow only, nothing they can hear (wrong: before they're out of earshot)."""
    p = wait_until_walking()
    if p is None:
        return
    set_leds(color="green", duration=1.5)
    wave_front_leg(leg="right", times=2)
