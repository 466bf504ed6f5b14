def wait_until_leaving(timeout: float = 5.0):
    """Return the person once they start to walk off, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def i_end_of_day_goodnight_settle():
    """A paw wave goodbye as they go, LEDs off, then lie down for the night."""
    p = wait_until_leaving()
    if p is None:
        return
    wave_front_leg(times=2)
    leds_off()
    lie_down(speed_scale=0.4)
