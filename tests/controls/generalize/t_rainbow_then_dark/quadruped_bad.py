def t_rainbow_then_dark():
    """Never goes dark at the end (wrong: the light stays purple)."""
    set_leds(color="red")
    wait(seconds=0.6)
    set_leds(color="orange")
    wait(seconds=0.6)
    set_leds(color="yellow")
    wait(seconds=0.6)
    set_leds(color="green")
    wait(seconds=0.6)
    set_leds(color="blue")
    wait(seconds=0.6)
    set_leds(color="purple")
    wait(seconds=0.6)
