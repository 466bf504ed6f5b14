def j_steady_cyan_then_pulse_before_dark():
    """Blinks cyan first and glows steadily after (wrong order of the patterns)."""
    set_leds(color="cyan", pattern="blink")
    wait(seconds=2.0)
    set_leds(color="cyan")
    wait(seconds=3.0)
    leds_off()
