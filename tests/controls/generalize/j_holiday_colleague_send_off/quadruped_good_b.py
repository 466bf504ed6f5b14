def wait_until_leaving(timeout: float = 5.0):
    """Return the person once they start to walk off, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def j_holiday_colleague_send_off():
    """The happy sound and a pink blink, turning on the spot to watch them go."""
    p = wait_until_leaving()
    if p is None:
        return
    play_sound(sound="happy")
    set_leds(color="pink", pattern="blink", duration=2.0)
    for i in range(4):
        p = nearest_person()
        if p is None:
            break
        face_person(person=p)
        wait(seconds=1.0)
