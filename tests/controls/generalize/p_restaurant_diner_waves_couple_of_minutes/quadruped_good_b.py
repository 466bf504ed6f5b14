def wait_until_waving(timeout: float = 15.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def p_restaurant_diner_waves_couple_of_minutes():
    """Turns to them, raises a paw once and pulses yellow."""
    p = wait_until_waving()
    if p is None:
        return
    face_person(person=p)
    wave_front_leg(leg="left", times=1)
    set_leds(color="yellow", pattern="pulse", duration=2.0)
    wait(seconds=2.0)
