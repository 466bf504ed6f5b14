def e_green_yellow_red_then_off(hold: float = 1.0):
    """Green, yellow, red, a second each, then off."""
    set_light(color="green")
    wait(seconds=hold)
    set_light(color="yellow")
    wait(seconds=hold)
    set_light(color="red")
    wait(seconds=hold)
    lights_off()
