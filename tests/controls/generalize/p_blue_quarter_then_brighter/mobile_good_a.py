def p_blue_quarter_then_brighter():
    """Blue at 25 % for 2 s, then full brightness for 2 s, then off."""
    set_light(color="blue", brightness=0.25)
    wait(seconds=2.0)
    set_light(color="blue", brightness=1.0)
    wait(seconds=2.0)
    lights_off()
