def p_several_white_flashes_during_full_circle_right():
    """Turns first and flashes after the turn."""
    rotate(angle=-2 * math.pi)
    for i in range(5):
        set_leds(color="white", duration=0.3)
        wait(seconds=0.6)
