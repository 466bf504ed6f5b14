def v_red_yellow_green_fifty_cm_each():
    """Three 0.5 m legs, the light red, yellow, then green."""
    set_leds(color="red")
    walk(distance=0.5)
    set_leds(color="yellow")
    walk(distance=0.5)
    set_leds(color="green")
    walk(distance=0.5)
