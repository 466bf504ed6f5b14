def m_embarrassed_look_down_dim_pink():
    """Shrinks down with the nose tipped to the floor, a faint pink pulse, then back up slowly."""
    set_body_pose(height=-0.1, pitch=0.35, speed_scale=0.4)
    set_leds(color="pink", pattern="pulse", brightness=0.3)
    wait(seconds=2.5)
    set_body_pose(speed_scale=0.4)
    leds_off()
