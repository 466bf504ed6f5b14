def e_green_yellow_red_then_off(hold: float = 1.0):
    """Green, red, yellow (wrong: the second and last colours swapped)."""
    set_leds(color="green")
    wait(seconds=hold)
    set_leds(color="red")
    wait(seconds=hold)
    set_leds(color="yellow")
    wait(seconds=hold)
    leds_off()
