def k_thinking_tilt_head_pulse_yellow():
    """The body rolls to one side while the LEDs pulse yellow."""
    set_leds(color="yellow", pattern="pulse")
    set_body_pose(roll=0.25, speed_scale=0.5)
    wait(seconds=3.0)
    stand()
    leds_off()
