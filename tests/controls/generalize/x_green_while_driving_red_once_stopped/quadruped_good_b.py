def x_green_while_driving_red_once_stopped():
    """Green while translating slowly, a pause, then red."""
    set_leds(color="green", brightness=0.6)
    translate(forward=1.0, speed=0.3)
    wait(seconds=0.3)
    set_leds(color="red")
    wait(seconds=1.5)
