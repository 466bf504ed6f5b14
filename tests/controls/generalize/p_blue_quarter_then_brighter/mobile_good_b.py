def p_blue_quarter_then_brighter():
    """Blue at a quarter, then at 60 %."""
    set_light(color="blue", brightness=0.25)
    wait(seconds=2.0)
    set_light(color="blue", brightness=0.6)
    wait(seconds=2.0)
