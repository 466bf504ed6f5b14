def m_quick_double_blink_green():
    """Two seconds of the green blink pattern (wrong: four flashes, not two)."""
    set_leds(color="green", pattern="blink", duration=2.0)
    wait(seconds=2.3)
