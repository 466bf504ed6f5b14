def r_pulse_green_five_silent_still():
    """A softer green pulse switched off by hand after five seconds."""
    set_leds(color="green", pattern="pulse", brightness=0.6)
    wait(seconds=5.0)
    leds_off()
    wait(seconds=0.3)
