def t_rainbow_then_dark():
    """Timed flashes of each colour with dark gaps."""
    set_light(color="red", duration=0.5)
    wait(seconds=0.8)
    set_light(color="orange", duration=0.5)
    wait(seconds=0.8)
    set_light(color="yellow", duration=0.5)
    wait(seconds=0.8)
    set_light(color="green", duration=0.5)
    wait(seconds=0.8)
    set_light(color="blue", duration=0.5)
    wait(seconds=0.8)
    set_light(color="purple", duration=0.5)
    wait(seconds=0.8)
