def r_back_60_blue_right_45_yellow():
    """Swaps the colours: yellow for backing up, blue for the turn."""
    set_leds(color="yellow")
    walk(distance=-0.6)
    set_leds(color="blue")
    rotate(angle=-0.7854)
