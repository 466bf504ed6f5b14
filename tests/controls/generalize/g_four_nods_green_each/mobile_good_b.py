def g_four_nods_green_each(nods: int = 4):
    """A timed green flash as each slower nod starts."""
    for i in range(nods):
        set_light(color="green", duration=0.8)
        tilt_head(angle=0.3, speed=1.0)
        tilt_head(angle=0.0, speed=1.0)
        wait(seconds=0.4)
