def m_embarrassed_look_down_dim_pink():
    """Head down at the floor for three seconds under a dim pink glow, without a sound."""
    set_light(color="pink", brightness=0.4)
    tilt_head(angle=0.5)
    wait(seconds=2.8)
    look_forward()
    lights_off()
