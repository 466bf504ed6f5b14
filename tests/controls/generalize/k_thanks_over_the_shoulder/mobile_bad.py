def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def k_thanks_over_the_shoulder():
    """Only nods and glows as they walk off, nothing they can hear (wrong: before they're out of earshot)."""
    p = wait_until_walking()
    if p is None:
        return
    set_light(color="green", duration=1.5)
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
    wait(seconds=1.0)
