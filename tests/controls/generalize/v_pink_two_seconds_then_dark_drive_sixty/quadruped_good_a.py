def v_pink_two_seconds_then_dark_drive_sixty():
    """Pink LEDs for 2 s, off, then walk 0.6 m."""
    set_leds(color="pink")
    wait(seconds=2.0)
    leds_off()
    walk(distance=0.6)
