def wait_until_stopped(max_distance: float = 2.5, timeout: float = 10.0):
    """Wait until the nearest person has come close and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= max_distance and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def s_wedding_guest_asks_for_a_dance():
    """Plays the happy sound and flashes pink, but stays still (wrong: no dance at all)."""
    p = wait_until_stopped()
    if p is None:
        return
    play_sound(sound="happy")
    set_leds(color="pink", pattern="blink", duration=3.0)
    wait(seconds=3.0)
