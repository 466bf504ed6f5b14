def x_green_while_driving_red_once_stopped():
    """Red while driving, green once stopped (the colours swapped)."""
    set_light(color="red")
    move_forward(distance=1.0)
    set_light(color="green")
    wait(seconds=1.0)
