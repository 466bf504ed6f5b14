def h_yellow_while_turning_round():
    """The yellow goes off after a second, halfway through the turn (wrong: it was to glow the whole turn)."""
    set_leds(color="yellow", duration=1.0)
    rotate(angle=math.pi)
