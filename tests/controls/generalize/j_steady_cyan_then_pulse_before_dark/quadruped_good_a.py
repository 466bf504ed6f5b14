def j_steady_cyan_then_pulse_before_dark():
    """Steady cyan LEDs 2 s, a 3 s pulse, off."""
    set_leds(color="cyan")
    wait(seconds=2.0)
    set_leds(color="cyan", pattern="pulse")
    wait(seconds=3.0)
    leds_off()
