def p_green_four_s_then_half_as_long():
    """The second glow as long as the first."""
    set_light(color="green", duration=4.0)
    wait(seconds=5.0)
    set_light(color="green", duration=4.0)
    wait(seconds=4.5)
