def p_five_flashes_in_all_red_blue():
    """By hand, starting with blue."""
    for color in ["blue", "red", "blue", "red", "blue"]:
        set_leds(color=color)
        wait(seconds=0.5)
        leds_off()
        wait(seconds=0.3)
