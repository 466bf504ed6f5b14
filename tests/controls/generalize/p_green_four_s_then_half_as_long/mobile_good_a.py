def p_green_four_s_then_half_as_long():
    """Green for 4 s, off for 1 s, green for 2 s, off."""
    set_light(color="green")
    wait(seconds=4.0)
    lights_off()
    wait(seconds=1.0)
    set_light(color="green")
    wait(seconds=2.0)
    lights_off()
    wait(seconds=0.3)
