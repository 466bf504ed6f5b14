def l_red_twice_green_3_times_red_once_more():
    """The blink pattern, run for as many on-phases as each colour needs."""
    set_leds(color="red", pattern="blink", duration=1.0)
    wait(seconds=1.2)
    set_leds(color="green", pattern="blink", duration=1.5)
    wait(seconds=1.7)
    set_leds(color="red", pattern="blink", duration=0.5)
    wait(seconds=0.7)
