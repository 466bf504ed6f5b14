def t_rainbow_then_dark():
    """Leaves out orange (wrong colours)."""
    set_light(color="red")
    wait(seconds=0.6)
    set_light(color="yellow")
    wait(seconds=0.6)
    set_light(color="green")
    wait(seconds=0.6)
    set_light(color="blue")
    wait(seconds=0.6)
    set_light(color="purple")
    wait(seconds=0.6)
    lights_off()
