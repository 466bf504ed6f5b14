def wait_until_waving(timeout: float = 10.0):
    """Return the person once they wave, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def s_forecourt_driver_waves_you_across():
    """A nod and a word of thanks, then it crosses slowly."""
    p = wait_until_waving()
    if p is None:
        return
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
    say(text="Cheers, much appreciated.")
    move_forward(distance=1.5, speed=0.3)
