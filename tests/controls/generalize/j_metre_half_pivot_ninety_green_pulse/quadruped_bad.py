def j_metre_half_pivot_ninety_green_pulse():
    """Pivots first, then walks the metre and a half (wrong order: it ends to the left)."""
    set_leds(color="green", pattern="pulse")
    rotate(angle=math.pi / 2, speed=0.8)
    leds_off()
    walk(distance=1.5)
