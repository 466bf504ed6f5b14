def wait_for_wave(timeout: float = 15.0):
    """Return the person once they wave, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def n_office_birthday_wave_celebrate_stay():
    """On the wave: a chime, a blinking purple for two seconds and a happy wiggle of the head."""
    p = wait_for_wave()
    if p is None:
        return
    play_sound(sound="chime")
    set_light(color="purple", pattern="blink", duration=2.0)
    pan_head(angle=0.3)
    pan_head(angle=-0.3)
    look_forward()
    wait(seconds=1.5)
