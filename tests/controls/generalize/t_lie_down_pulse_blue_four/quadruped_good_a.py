def t_lie_down_pulse_blue_four():
    """Lie down, a 4 s blue pulse, then stand and switch off."""
    lie_down()
    set_leds(color="blue", pattern="pulse", duration=4.0)
    wait(seconds=4.0)
    stand()
    leds_off()
