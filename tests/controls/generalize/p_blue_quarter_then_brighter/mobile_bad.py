def p_blue_quarter_then_brighter():
    """Gets it backwards: bright first, then a quarter."""
    set_light(color="blue", brightness=1.0)
    wait(seconds=2.0)
    set_light(color="blue", brightness=0.25)
    wait(seconds=2.0)
    lights_off()
