def x_nods_in_red_yellow_green():
    """Red for all three nods."""
    set_leds(color="red")
    for i in range(3):
        set_body_pose(pitch=0.3)
        stand()
    leds_off()
