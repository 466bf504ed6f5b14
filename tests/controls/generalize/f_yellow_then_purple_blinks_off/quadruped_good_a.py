def f_yellow_then_purple_blinks_off():
    """Steady yellow for 2 s, purple blinking for 2 s (four flashes), then off."""
    set_leds(color="yellow")
    wait(seconds=2.0)
    set_leds(color="purple", pattern="blink", duration=2.0)
    wait(seconds=2.0)
    leds_off()
