def flash(color: str = "red", times: int = 1):
    """Flash the light in a colour a number of times."""
    for i in range(times):
        set_light(color=color)
        wait(seconds=0.4)
        lights_off()
        wait(seconds=0.3)


def l_red_twice_green_3_times_red_once_more():
    """Red twice, green three times, red once more."""
    flash(color="red", times=2)
    flash(color="green", times=3)
    flash(color="red", times=1)
