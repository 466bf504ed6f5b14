def v_red_yellow_green_fifty_cm_each():
    """Shows the three colours first and then walks the 1.5 m in one go."""
    for colour in ["red", "yellow", "green"]:
        set_leds(color=colour)
        wait(seconds=0.5)
    walk(distance=1.5)
