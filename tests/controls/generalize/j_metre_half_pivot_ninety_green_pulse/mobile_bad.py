def j_metre_half_pivot_ninety_green_pulse():
    """Pulses green the whole way, forward as well (wrong: only while it pivots)."""
    set_light(color="green", pattern="pulse")
    move_forward(distance=1.5)
    rotate(angle=math.pi / 2, speed=0.8)
    lights_off()
