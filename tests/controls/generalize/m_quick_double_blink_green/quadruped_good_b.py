def m_quick_double_blink_green():
    """Two very short dimmer green blips, then the LEDs off."""
    for i in range(2):
        set_leds(color="green", brightness=0.7)
        wait(seconds=0.15)
        leds_off()
        wait(seconds=0.3)
