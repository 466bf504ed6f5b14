def wait_for_wave(timeout: float = 15.0):
    """Return the person once they wave (doing nothing meanwhile), or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def m_if_waved_at_wave_back_else_still():
    """Motionless until the wave, then a paw wave back."""
    p = wait_for_wave()
    if p is None:
        return
    wave_front_leg(leg="right", times=2)
