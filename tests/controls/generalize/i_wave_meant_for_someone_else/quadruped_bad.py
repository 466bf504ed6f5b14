def i_wave_meant_for_someone_else():
    """Waves a paw back at them (wrong: the wave was not for it)."""
    p = wait_for_person(max_distance=3.5, timeout=10.0)
    if p is None:
        return
    wave_front_leg(times=2)
