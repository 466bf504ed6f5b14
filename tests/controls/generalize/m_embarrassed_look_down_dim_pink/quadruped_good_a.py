def m_embarrassed_look_down_dim_pink():
    """Nose down for three seconds with the LEDs a half-bright pink."""
    set_leds(color="pink", brightness=0.5)
    set_body_pose(pitch=0.3)
    wait(seconds=2.8)
    stand()
    leds_off()
