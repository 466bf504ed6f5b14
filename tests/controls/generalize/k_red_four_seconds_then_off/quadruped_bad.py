def k_red_four_seconds_then_off():
    """Red for four seconds but left on at the end (wrong: then off)."""
    set_leds(color="red")
    wait(seconds=4.0)
