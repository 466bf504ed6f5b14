def x_green_while_driving_red_once_stopped():
    """Dimmer green while driving slowly, a pause, then steady red."""
    set_light(color="green", brightness=0.5)
    move_forward(distance=1.0, speed=0.3)
    wait(seconds=0.3)
    set_light(color="red", brightness=0.7)
    wait(seconds=1.5)
    lights_off()
