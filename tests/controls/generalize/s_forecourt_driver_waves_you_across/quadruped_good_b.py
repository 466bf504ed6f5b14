def wait_until_waving(timeout: float = 10.0):
    """Return the person once they wave, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def s_forecourt_driver_waves_you_across():
    """A chime and a green glow as thanks, then it crosses."""
    p = wait_until_waving()
    if p is None:
        return
    play_sound(sound="chime")
    set_leds(color="green", duration=1.0)
    wait(seconds=1.0)
    walk(distance=1.5, speed=0.6)
