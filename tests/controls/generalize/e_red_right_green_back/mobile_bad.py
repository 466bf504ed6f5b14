def e_red_right_green_back():
    """Left first with red, then right with green (wrong: the directions are swapped)."""
    set_light(color="red")
    rotate(angle=math.pi / 2, speed=1.0)
    set_light(color="green")
    rotate(angle=-math.pi / 2, speed=1.0)
    lights_off()
