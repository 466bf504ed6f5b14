def x_nods_in_red_yellow_green():
    """Set each colour, then nod."""
    for c in ["red", "yellow", "green"]:
        set_light(color=c)
        tilt_head(angle=0.35)
        tilt_head(angle=0.0)
    lights_off()
