def v_pink_two_seconds_then_dark_drive_sixty():
    """Glows pink for four seconds instead of two."""
    set_leds(color="pink")
    wait(seconds=4.0)
    leds_off()
    walk(distance=0.6)
