def wait_until_leaving(timeout: float = 5.0):
    """Return the person once they start to walk off, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def i_end_of_day_goodnight_settle():
    """Waves, then walks them to the door before lying down (wrong: it was to settle right where it is)."""
    p = wait_until_leaving()
    if p is None:
        return
    wave_front_leg(times=2)
    navigate_to_person(person=p, distance=1.5, timeout=6.0)
    leds_off()
    lie_down(speed_scale=0.4)
