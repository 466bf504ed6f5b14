def wait_for_wave(timeout: float = 15.0):
    """Return the person once they wave, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def n_office_birthday_wave_celebrate_stay():
    """A happy sound and one steady glow (wrong: a few flashes are asked for)."""
    p = wait_for_wave()
    if p is None:
        return
    play_sound(sound="happy")
    set_leds(color="pink")
    wait(seconds=2.0)
    leds_off()
