def wait_for_wave(timeout: float = 15.0):
    """Return the person once they wave (doing nothing meanwhile), or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def m_if_waved_at_wave_back_else_still():
    """Still until the wave, then a 'hi!' and a little side-to-side head wag."""
    p = wait_for_wave()
    if p is None:
        return
    say(text="Hi there!", wait=False)
    pan_head(angle=0.5, speed=2.5)
    pan_head(angle=-0.5, speed=2.5)
    pan_head(angle=0.5, speed=2.5)
    look_forward()
