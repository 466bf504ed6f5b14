def g_four_nods_green_each():
    """Flashes green four times, then nods four times (wrong: the flashes do not go with the nods)."""
    for i in range(4):
        set_leds(color="green", duration=0.3)
        wait(seconds=0.6)
    for i in range(4):
        set_body_pose(pitch=0.3, speed_scale=0.8)
        set_body_pose(pitch=0.0, speed_scale=0.8)
