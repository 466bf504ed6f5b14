def x_green_while_driving_red_once_stopped():
    """Switches to red halfway through the walk."""
    set_leds(color="green")
    walk(distance=0.5)
    set_leds(color="red")
    walk(distance=0.5)
    wait(seconds=1.0)
