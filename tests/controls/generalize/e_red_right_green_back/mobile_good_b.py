def e_red_right_green_back():
    """Each turn in two halves, its light on just for it."""
    set_light(color="red", brightness=0.7)
    rotate(angle=-math.radians(45), speed=0.8)
    rotate(angle=-math.radians(45), speed=0.8)
    lights_off()
    wait(seconds=0.3)
    set_light(color="green", brightness=0.7)
    rotate(angle=math.radians(45), speed=0.8)
    rotate(angle=math.radians(45), speed=0.8)
    wait(seconds=0.5)
