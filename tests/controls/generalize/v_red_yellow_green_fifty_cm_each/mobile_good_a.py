def v_red_yellow_green_fifty_cm_each():
    """Three 0.5 m legs, the light red, yellow, then green."""
    set_light(color="red")
    move_forward(distance=0.5)
    set_light(color="yellow")
    move_forward(distance=0.5)
    set_light(color="green")
    move_forward(distance=0.5)
