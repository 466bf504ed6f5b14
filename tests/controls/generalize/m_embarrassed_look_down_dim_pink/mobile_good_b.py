def m_embarrassed_look_down_dim_pink():
    """A faint pink pulse, the head sinking slowly a little way down, held, then slowly back up."""
    set_light(color="pink", pattern="pulse", brightness=0.3, duration=4.0)
    tilt_head(angle=0.35, speed=0.6)
    wait(seconds=2.4)
    tilt_head(angle=0.0, speed=0.6)
    wait(seconds=0.5)
