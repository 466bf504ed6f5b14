def k_thinking_tilt_head_pulse_yellow():
    """A steady yellow glow, not a pulse (wrong: pulse yellow)."""
    set_leds(color="yellow")
    set_body_pose(roll=0.25, speed_scale=0.5)
    wait(seconds=3.0)
    stand()
    leds_off()
