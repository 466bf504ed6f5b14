def f_yellow_then_purple_blinks_off(blinks: int = 4):
    """A timed yellow, then four purple flashes by hand, ending dark."""
    set_leds(color="yellow", brightness=0.8, duration=2.0)
    wait(seconds=2.0)
    for i in range(blinks):
        set_leds(color="purple")
        wait(seconds=0.3)
        leds_off()
        wait(seconds=0.3)
