def x_nods_in_red_yellow_green():
    """The colours in the wrong order (green first)."""
    for c in ["green", "yellow", "red"]:
        set_light(color=c)
        tilt_head(angle=0.35)
        tilt_head(angle=0.0)
    lights_off()
