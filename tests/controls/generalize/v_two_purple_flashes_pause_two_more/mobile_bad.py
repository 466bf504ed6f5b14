def v_two_purple_flashes_pause_two_more():
    """Four evenly spaced flashes, with no pause in the middle."""
    for i in range(4):
        set_light(color="purple", duration=0.3)
        wait(seconds=0.6)
