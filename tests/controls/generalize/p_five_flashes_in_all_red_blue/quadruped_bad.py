def p_five_flashes_in_all_red_blue():
    """Three red then two blue: not alternating."""
    for color in ["red", "red", "red", "blue", "blue"]:
        set_leds(color=color, duration=0.3)
        wait(seconds=0.6)
