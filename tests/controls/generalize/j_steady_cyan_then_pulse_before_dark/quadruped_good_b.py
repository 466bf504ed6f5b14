def j_steady_cyan_then_pulse_before_dark():
    """2 s steady, then a slightly longer pulse, each on a timer."""
    set_leds(color="cyan", duration=2.0)
    wait(seconds=2.0)
    set_leds(color="cyan", pattern="pulse", duration=3.2)
    wait(seconds=3.5)
