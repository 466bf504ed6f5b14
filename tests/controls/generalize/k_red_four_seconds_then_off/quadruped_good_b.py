def k_red_four_seconds_then_off():
    """Red LEDs on, wait four seconds, switch them off."""
    set_leds(color="red")
    wait(seconds=4.0)
    leds_off()
    wait(seconds=0.5)
