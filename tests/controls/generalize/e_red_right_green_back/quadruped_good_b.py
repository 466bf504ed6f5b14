def e_red_right_green_back():
    """Each turn in two halves, its light on just for it."""
    set_leds(color="red", brightness=0.7)
    rotate(angle=-math.radians(45), speed=0.8)
    rotate(angle=-math.radians(45), speed=0.8)
    leds_off()
    wait(seconds=0.3)
    set_leds(color="green", brightness=0.7)
    rotate(angle=math.radians(45), speed=0.8)
    rotate(angle=math.radians(45), speed=0.8)
    wait(seconds=0.5)
