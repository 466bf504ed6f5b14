def p_blue_quarter_then_brighter():
    """A quarter for 2 s, then stepping up to half and three quarters."""
    set_leds(color="blue", brightness=0.25)
    wait(seconds=2.0)
    set_leds(color="blue", brightness=0.5)
    wait(seconds=1.0)
    set_leds(color="blue", brightness=0.75)
    wait(seconds=1.0)
