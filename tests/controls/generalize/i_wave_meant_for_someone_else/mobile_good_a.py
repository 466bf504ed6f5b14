def i_wave_meant_for_someone_else():
    """Does nothing at all while they wave and walk on."""
    wait(seconds=9.0)
