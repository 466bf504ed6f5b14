def x_green_while_driving_red_once_stopped():
    """Green on, walk 1 m, red on."""
    set_leds(color="green")
    walk(distance=1.0)
    set_leds(color="red")
    wait(seconds=1.0)
