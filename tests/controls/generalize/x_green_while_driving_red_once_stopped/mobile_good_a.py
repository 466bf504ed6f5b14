def x_green_while_driving_red_once_stopped():
    """Green on, drive 1 m, red on."""
    set_light(color="green")
    move_forward(distance=1.0)
    set_light(color="red")
    wait(seconds=1.0)
