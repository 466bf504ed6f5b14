def wait_for_wave(timeout: float = 15.0):
    """Return the person once they wave (doing nothing meanwhile), or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def m_if_waved_at_wave_back_else_still():
    """Keeps still until the wave, then looks at them, nods and blinks green."""
    p = wait_for_wave()
    if p is None:
        return
    look_at_person(person=p)
    set_light(color="green", pattern="blink", duration=1.5)
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
    wait(seconds=1.0)
