def e_green_yellow_red_then_off(hold: float = 1.0):
    """Green, yellow, red, a second each, then off."""
    set_leds(color="green")
    wait(seconds=hold)
    set_leds(color="yellow")
    wait(seconds=hold)
    set_leds(color="red")
    wait(seconds=hold)
    leds_off()
