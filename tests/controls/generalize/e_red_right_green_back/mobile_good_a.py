def e_red_right_green_back():
    """Red for the right turn, green for the turn back."""
    set_light(color="red")
    rotate(angle=-math.pi / 2, speed=1.0)
    set_light(color="green")
    rotate(angle=math.pi / 2, speed=1.0)
    lights_off()
