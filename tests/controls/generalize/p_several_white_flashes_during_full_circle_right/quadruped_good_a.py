def p_several_white_flashes_during_full_circle_right():
    """Four quarter turns right, a white flash with each."""
    for i in range(4):
        set_leds(color="white", duration=0.5)
        rotate(angle=-math.pi / 2)
