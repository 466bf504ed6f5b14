def l_red_twice_green_3_times_red_once_more():
    """Timed flashes from a list of colours."""
    for color in ["red", "red", "green", "green", "green", "red"]:
        set_light(color=color, duration=0.3)
        wait(seconds=0.6)
