def t_lie_down_pulse_blue_four():
    """Starts pulsing while still standing, then lies down (wrong: pulse while lying)."""
    set_leds(color="blue", pattern="pulse", duration=4.0)
    lie_down()
    wait(seconds=3.0)
    stand()
    leds_off()
