def l_red_twice_green_3_times_red_once_more():
    """Starts with green (wrong order: red first)."""
    for color in ["green", "green", "green", "red", "red", "red"]:
        set_leds(color=color, duration=0.3)
        wait(seconds=0.6)
