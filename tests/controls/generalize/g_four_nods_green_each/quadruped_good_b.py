def g_four_nods_green_each(nods: int = 4):
    """A timed green flash as each nod starts."""
    for i in range(nods):
        set_leds(color="green", duration=1.0)
        set_body_pose(pitch=0.25, speed_scale=0.6)
        set_body_pose(pitch=0.0, speed_scale=0.6)
        wait(seconds=0.5)
