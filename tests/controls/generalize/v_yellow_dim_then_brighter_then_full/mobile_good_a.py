def v_yellow_dim_then_brighter_then_full():
    """Yellow at 0.25, 0.6 and 1.0, a second each, then off."""
    set_light(color="yellow", brightness=0.25)
    wait(seconds=1.0)
    set_light(color="yellow", brightness=0.6)
    wait(seconds=1.0)
    set_light(color="yellow", brightness=1.0)
    wait(seconds=1.0)
    lights_off()
