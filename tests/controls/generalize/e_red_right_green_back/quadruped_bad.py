def e_red_right_green_back():
    """Left first with red, then right with green (wrong: the directions are swapped)."""
    set_leds(color="red")
    rotate(angle=math.pi / 2, speed=1.0)
    set_leds(color="green")
    rotate(angle=-math.pi / 2, speed=1.0)
    leds_off()
