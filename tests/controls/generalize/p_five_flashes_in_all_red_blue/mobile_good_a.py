def p_five_flashes_in_all_red_blue():
    """Red, blue, red, blue, red, half a second each with gaps."""
    for color in ["red", "blue", "red", "blue", "red"]:
        set_light(color=color)
        wait(seconds=0.5)
        lights_off()
        wait(seconds=0.5)
