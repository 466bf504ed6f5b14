def j_metre_half_pivot_ninety_green_pulse():
    """1.5 m forward dark, green pulse on, quarter turn left, light off."""
    move_forward(distance=1.5)
    set_light(color="green", pattern="pulse")
    rotate(angle=math.pi / 2, speed=0.8)
    lights_off()
