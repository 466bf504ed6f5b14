def j_metre_half_pivot_ninety_green_pulse():
    """Forward in two halves, then a dimmer green pulse over a slow pivot in two steps."""
    move_forward(distance=0.75, speed=0.4)
    move_forward(distance=0.75, speed=0.4)
    set_light(color="green", pattern="pulse", brightness=0.7)
    rotate(angle=math.pi / 4, speed=0.6)
    rotate(angle=math.pi / 4, speed=0.6)
    lights_off()
