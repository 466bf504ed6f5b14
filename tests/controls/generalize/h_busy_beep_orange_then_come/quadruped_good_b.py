def wait_for_call(timeout: float = 5.0):
    """Return the person once they have started calling, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and (p.speaking or p.last_said):
            return p
        wait(seconds=0.1)
    return None


def h_busy_beep_orange_then_come():
    """Orange blinking LEDs and two beeps, a wait, then over to 1.2 m."""
    p = wait_for_call()
    if p is None:
        return
    set_leds(color="orange", pattern="blink", duration=2.5)
    play_sound(sound="beep")
    wait(seconds=0.5)
    play_sound(sound="beep")
    wait(seconds=3.0)
    navigate_to_person(person=p, distance=1.2, speed=0.6, timeout=15.0)
