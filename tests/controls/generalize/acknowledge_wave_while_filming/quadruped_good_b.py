def wait_for_wave(timeout: float = 12.0):
    """Wait until the person waves; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def acknowledge_wave_while_filming(pause: float = 1.0):
    """When they wave: a happy sound, and a second one a moment later; nothing moves."""
    p = wait_for_wave(timeout=12.0)
    if p is None:
        return
    play_sound(sound="happy")
    wait(seconds=pause + 1.0)
    play_sound(sound="beep")
