def h_pulse_purple_then_three_white():
    """Flashes white three times first and pulses purple after (wrong order)."""
    set_leds(color="white", pattern="blink", duration=1.5)
    wait(seconds=1.8)
    set_leds(color="purple", pattern="pulse", duration=3.0)
    wait(seconds=3.0)
