def e_red_right_green_back():
    """Red for the right turn, green for the turn back."""
    set_leds(color="red")
    rotate(angle=-math.pi / 2, speed=1.0)
    set_leds(color="green")
    rotate(angle=math.pi / 2, speed=1.0)
    leds_off()
