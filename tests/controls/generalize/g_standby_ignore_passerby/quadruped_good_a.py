def g_standby_ignore_passerby():
    """Do nothing at all while they pass."""
    wait(seconds=9.0)
