def v_two_purple_flashes_pause_two_more():
    """Three flashes after the pause instead of two."""
    for i in range(2):
        set_leds(color="purple", duration=0.3)
        wait(seconds=0.6)
    wait(seconds=2.0)
    for i in range(3):
        set_leds(color="purple", duration=0.3)
        wait(seconds=0.6)
