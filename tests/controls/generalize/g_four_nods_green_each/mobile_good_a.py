def g_four_nods_green_each():
    """Each nod: green on, head down and up, green off."""
    for i in range(4):
        set_light(color="green")
        tilt_head(angle=0.35, speed=2.0)
        tilt_head(angle=0.0, speed=2.0)
        lights_off()
        wait(seconds=0.3)
