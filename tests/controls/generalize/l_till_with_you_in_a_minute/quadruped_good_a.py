def wait_until_stopped(distance: float = 2.5, timeout: float = 10.0):
    """Return the person once they have come within distance and stopped walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= distance and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def l_till_with_you_in_a_minute():
    """A quick beep and a yellow glow as soon as they stop."""
    p = wait_until_stopped(2.5)
    if p is None:
        return
    play_sound(sound="beep")
    set_leds(color="yellow", duration=2.0)
    wait(seconds=2.0)
