def r_pulse_green_five_silent_still():
    """Pulses green for only two seconds (wrong duration)."""
    set_leds(color="green", pattern="pulse", duration=2.0)
    wait(seconds=2.5)
