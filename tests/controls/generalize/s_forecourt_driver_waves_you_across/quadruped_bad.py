def wait_until_waving(timeout: float = 10.0):
    """Return the person once they wave, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def s_forecourt_driver_waves_you_across():
    """Thanks them, then walks three metres (wrong: one and a half)."""
    p = wait_until_waving()
    if p is None:
        return
    play_sound(sound="happy")
    walk(distance=3.0, speed=0.6)
