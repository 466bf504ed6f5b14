def i_wave_meant_for_someone_else():
    """Stands as it is while they wave and walk on."""
    wait(seconds=9.0)
