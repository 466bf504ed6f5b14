def v_lie_down_slowly_five_seconds_blue_twice():
    """Lies down at the usual pace (under two seconds)."""
    lie_down()
    for i in range(2):
        set_leds(color="blue", duration=0.4)
        wait(seconds=0.8)
