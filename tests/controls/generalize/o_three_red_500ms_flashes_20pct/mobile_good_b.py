def o_three_red_500ms_flashes_20pct(on_s: float = 0.5, off_s: float = 0.5):
    """Switches the dim red on and off by hand: 500 ms on, 500 ms off, three times."""
    for i in range(3):
        set_light(color="red", brightness=0.2)
        wait(seconds=on_s)
        lights_off()
        wait(seconds=off_s)
