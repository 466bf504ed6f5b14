def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None

def u_poolside_boy_sets_off():
    """Two beeps after him once he has set off, with an orange blink for good measure."""
    p = wait_until_walking()
    if p is None:
        return
    wait(seconds=1.0)
    set_leds(color="orange", pattern="blink", duration=2.0)
    play_sound(sound="beep")
    wait(seconds=0.6)
    play_sound(sound="beep")
    wait(seconds=1.5)
