def o_three_red_500ms_flashes_20pct():
    """Gets the timing right but forgets the 20 % (wrong: full brightness)."""
    for i in range(3):
        set_leds(color="red", duration=0.5)
        wait(seconds=1.0)
