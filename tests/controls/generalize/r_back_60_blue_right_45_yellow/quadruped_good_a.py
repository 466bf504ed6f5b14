def r_back_60_blue_right_45_yellow():
    """Blue, back up 60 cm, yellow, turn 45 deg right."""
    set_leds(color="blue")
    walk(distance=-0.6)
    set_leds(color="yellow")
    rotate(angle=-0.7854)
