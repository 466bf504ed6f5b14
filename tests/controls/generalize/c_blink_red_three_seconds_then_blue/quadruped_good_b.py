def c_blink_red_three_seconds_then_blue(blinks: int = 3):
    """Blink red by hand, once a second for three seconds, then hold blue."""
    for i in range(blinks):
        set_leds(color="red", pattern="solid", duration=0.5)
        wait(seconds=1.0)
    set_leds(color="blue", pattern="solid", brightness=0.8)
    wait(seconds=1.5)
