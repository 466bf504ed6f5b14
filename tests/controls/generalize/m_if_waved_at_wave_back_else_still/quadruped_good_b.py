def wait_for_wave(timeout: float = 15.0):
    """Return the person once they wave (doing nothing meanwhile), or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def m_if_waved_at_wave_back_else_still():
    """Motionless until the wave, then turns to them, waves the left paw and glows green."""
    p = wait_for_wave()
    if p is None:
        return
    face_person(person=p)
    set_leds(color="green", duration=2.0)
    wave_front_leg(leg="left", times=3)
