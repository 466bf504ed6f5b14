def wait_until_waving(timeout: float = 15.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def p_restaurant_diner_waves_couple_of_minutes():
    """Walks over to the table right away."""
    p = wait_until_waving()
    if p is None:
        return
    set_leds(color="yellow", duration=3.0)
    navigate_to_person(person=p, distance=1.0)
