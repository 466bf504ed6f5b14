def p_five_flashes_in_all_red_blue():
    """Starts with blue, colours back to back, then off."""
    for color in ["blue", "red", "blue", "red", "blue"]:
        set_light(color=color)
        wait(seconds=0.4)
    lights_off()
    wait(seconds=0.3)
