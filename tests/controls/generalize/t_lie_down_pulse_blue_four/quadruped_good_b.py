def t_lie_down_pulse_blue_four():
    """Lie down slowly, a dimmer untimed pulse switched off after 4 s, then stand."""
    lie_down(speed_scale=0.4)
    wait(seconds=0.5)
    set_leds(color="blue", pattern="pulse", brightness=0.8)
    wait(seconds=4.0)
    leds_off()
    stand()
