def wait_for_wave(timeout: float = 15.0):
    """Return the person once they wave, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def n_office_birthday_wave_celebrate_stay():
    """On the wave: a paw wave back, a chime and yellow blinking."""
    p = wait_for_wave()
    if p is None:
        return
    set_leds(color="yellow", pattern="blink", duration=2.0)
    play_sound(sound="chime")
    wave_front_leg(leg="left", times=2)
    wait(seconds=1.0)
