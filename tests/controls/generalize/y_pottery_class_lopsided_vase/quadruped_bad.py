def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have come up and stopped in front, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None

def y_pottery_class_lopsided_vase():
    """Plays the alert sound and blinks red at the vase (wrong: not kind)."""
    p = wait_until_stopped()
    if p is None:
        return
    play_sound(sound="alert")
    set_leds(color="red", pattern="blink", duration=2.0)
    wait(seconds=2.0)
