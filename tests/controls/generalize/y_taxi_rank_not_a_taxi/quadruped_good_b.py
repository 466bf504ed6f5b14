def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def y_taxi_rank_not_a_taxi():
    """A red blink and a beep, as a no."""
    p = wait_until_waving()
    if p is None:
        return
    set_leds(color="red", pattern="blink", duration=2.0)
    play_sound(sound="beep")
    wait(seconds=2.0)
