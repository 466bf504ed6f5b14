def h_pulse_purple_then_three_white():
    """Pulse the LEDs purple for three seconds, then blink them white three times."""
    set_leds(color="purple", pattern="pulse", duration=3.0)
    wait(seconds=3.3)
    set_leds(color="white", pattern="blink", duration=1.5)
    wait(seconds=1.5)
