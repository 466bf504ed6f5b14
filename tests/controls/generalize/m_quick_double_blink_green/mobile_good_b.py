def m_quick_double_blink_green():
    """One second of the 2 Hz green blink: two flashes, and it turns itself off."""
    set_light(color="green", pattern="blink", duration=1.0)
    wait(seconds=1.3)
