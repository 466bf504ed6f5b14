def l_red_twice_green_3_times_red_once_more():
    """Red twice, green three times, red once more."""
    for i in range(2):
        set_leds(color="red", duration=0.4)
        wait(seconds=0.7)
    for i in range(3):
        set_leds(color="green", duration=0.4)
        wait(seconds=0.7)
    set_leds(color="red", duration=0.4)
    wait(seconds=0.7)
