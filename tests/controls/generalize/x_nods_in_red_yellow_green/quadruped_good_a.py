def x_nods_in_red_yellow_green():
    """Set each colour, then nod the body."""
    for c in ["red", "yellow", "green"]:
        set_leds(color=c)
        set_body_pose(pitch=0.3)
        stand()
    leds_off()
