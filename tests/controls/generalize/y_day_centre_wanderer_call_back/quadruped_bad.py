def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None

def y_day_centre_wanderer_call_back():
    """Blinks its LEDs at his back (wrong: he cannot see it, nothing heard)."""
    p = wait_until_walking()
    if p is None:
        return
    set_leds(color="yellow", pattern="blink", duration=3.0)
    wait(seconds=3.0)
