def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have come up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def n_museum_lost_child_keep_a_metre():
    """Flags him with a red light and the alert sound (wrong: no alarms, nothing red)."""
    p = wait_until_stopped()
    if p is None:
        return
    set_leds(color="red", pattern="blink", duration=2.0)
    play_sound(sound="alert")
    wait(seconds=2.0)
