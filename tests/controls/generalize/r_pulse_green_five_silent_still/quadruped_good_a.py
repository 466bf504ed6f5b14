def r_pulse_green_five_silent_still():
    """A green pulse that switches itself off after five seconds."""
    set_leds(color="green", pattern="pulse", duration=5.0)
    wait(seconds=5.5)
