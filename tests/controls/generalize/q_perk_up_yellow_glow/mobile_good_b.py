def q_perk_up_yellow_glow():
    """Starts a little droopy and dim yellow, then snaps the head up and brightens."""
    set_light(color="yellow", brightness=0.3)
    tilt_head(angle=0.3, speed=0.8)
    wait(seconds=0.5)
    tilt_head(angle=-0.1, speed=2.5)
    set_light(color="yellow", brightness=1.0)
    wait(seconds=1.0)
