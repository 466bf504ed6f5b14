def wait_until_walking(timeout: float = 5.0):
    """Wait until the person starts to walk; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def d_umbrella_left_behind():
    """An alert sound and orange blinking as they set off, turning to face them."""
    p = wait_until_walking(timeout=5.0)
    if p is None:
        return
    play_sound(sound="alert")
    set_leds(color="orange", pattern="blink", duration=2.0)
    face_person(person=p, speed=1.0)
    wait(seconds=1.0)
