def p_green_four_s_then_half_as_long():
    """Timed glows: 4 s, then (after a second of dark) 2 s."""
    set_light(color="green", duration=4.0)
    wait(seconds=5.0)
    set_light(color="green", duration=2.0)
    wait(seconds=2.5)
