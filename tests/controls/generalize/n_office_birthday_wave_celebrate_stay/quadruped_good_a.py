def wait_for_wave(timeout: float = 15.0):
    """Return the person once they wave, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def n_office_birthday_wave_celebrate_stay():
    """On the wave: the happy sound and three flashes in party colours."""
    p = wait_for_wave()
    if p is None:
        return
    play_sound(sound="happy")
    for color in ["orange", "green", "pink"]:
        set_leds(color=color, duration=0.3)
        wait(seconds=0.5)
