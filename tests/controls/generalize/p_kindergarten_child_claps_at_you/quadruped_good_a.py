def wait_until_waving(timeout: float = 15.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def p_kindergarten_child_claps_at_you():
    """Waves a paw back and plays the happy sound."""
    p = wait_until_waving()
    if p is None:
        return
    wave_front_leg(leg="right", times=2)
    play_sound(sound="happy")
