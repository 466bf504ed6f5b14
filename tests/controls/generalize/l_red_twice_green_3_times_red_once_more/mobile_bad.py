def l_red_twice_green_3_times_red_once_more():
    """Red twice, green only twice, red once (wrong count: green 3 times)."""
    for color in ["red", "red", "green", "green", "red"]:
        set_light(color=color, duration=0.3)
        wait(seconds=0.6)
