def p_five_flashes_in_all_red_blue():
    """Timed LED flashes, alternating from red."""
    for i in range(5):
        set_leds(color="red" if i % 2 == 0 else "blue", duration=0.3)
        wait(seconds=0.6)
