def g_four_nods_green_each():
    """Each nod: green on, nose down and up, green off."""
    for i in range(4):
        set_leds(color="green")
        set_body_pose(pitch=0.3, speed_scale=0.8)
        set_body_pose(pitch=0.0, speed_scale=0.8)
        leds_off()
        wait(seconds=0.3)
