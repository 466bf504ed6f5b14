def m_embarrassed_look_down_dim_pink():
    """Looks down for three seconds, but glows pink at full brightness (wrong: at most half)."""
    set_light(color="pink")
    tilt_head(angle=0.5)
    wait(seconds=2.8)
    look_forward()
    lights_off()
