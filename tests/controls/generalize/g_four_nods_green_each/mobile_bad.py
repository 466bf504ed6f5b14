def g_four_nods_green_each():
    """A steady green through all four nods (wrong: one long glow, not a flash per nod)."""
    set_light(color="green")
    for i in range(4):
        tilt_head(angle=0.35, speed=2.0)
        tilt_head(angle=0.0, speed=2.0)
    lights_off()
