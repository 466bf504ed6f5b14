def o_three_red_500ms_flashes_20pct():
    """On and off by hand at 20 % brightness: 500 ms each, three times."""
    for i in range(3):
        set_leds(color="red", brightness=0.2)
        wait(seconds=0.5)
        leds_off()
        wait(seconds=0.5)
