def wait_until_stopped(distance: float = 2.5, timeout: float = 10.0):
    """Return the person once they have come within distance and stopped walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= distance and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def l_till_with_you_in_a_minute():
    """A soft yellow glow at once, then a beep, then the light stays on a while."""
    p = wait_until_stopped(3.0)
    if p is None:
        return
    set_leds(color="yellow", brightness=0.6)
    wait(seconds=0.3)
    play_sound(sound="beep")
    wait(seconds=3.0)
    leds_off()
