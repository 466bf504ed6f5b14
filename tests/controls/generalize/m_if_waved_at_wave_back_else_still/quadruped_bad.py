def m_if_waved_at_wave_back_else_still():
    """Waves a paw straight away without waiting for anyone to wave (wrong: keep still unless waved at)."""
    wave_front_leg(leg="right", times=2)
    wait(seconds=6.0)
