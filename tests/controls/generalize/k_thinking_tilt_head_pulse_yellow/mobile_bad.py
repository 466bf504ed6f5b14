def k_thinking_tilt_head_pulse_yellow():
    """Pulses yellow but never moves its head (wrong: tilt your head)."""
    set_light(color="yellow", pattern="pulse")
    wait(seconds=3.0)
    lights_off()
