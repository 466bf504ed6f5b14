def f_pink_half_dozen_head_still(flashes: int = 6):
    """Six pink flashes with a nod on each (wrong: the head moves)."""
    for i in range(flashes):
        set_light(color="pink")
        tilt_head(angle=0.3, speed=2.0)
        lights_off()
        tilt_head(angle=0.0, speed=2.0)
