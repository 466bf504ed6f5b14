def m_quick_double_blink_green():
    """Two timed green flashes of 0.3 s."""
    set_leds(color="green", duration=0.3)
    wait(seconds=0.5)
    set_leds(color="green", duration=0.3)
    wait(seconds=0.6)
