def v_red_yellow_green_fifty_cm_each():
    """The colours in the wrong order: green, yellow, red."""
    set_light(color="green")
    move_forward(distance=0.5)
    set_light(color="yellow")
    move_forward(distance=0.5)
    set_light(color="red")
    move_forward(distance=0.5)
