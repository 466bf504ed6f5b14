def wait_until_waving(timeout: float = 10.0):
    """Return the person once they wave, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def q_snagged_on_cable_ask_for_help():
    """When they wave, blinks orange and beeps twice."""
    p = wait_until_waving()
    if p is None:
        return
    set_leds(color="orange", pattern="blink", duration=3.0)
    play_sound(sound="beep")
    wait(seconds=0.8)
    play_sound(sound="beep")
    wait(seconds=2.0)
