def k_thinking_tilt_head_pulse_yellow():
    """A yellow pulse while the head tilts down a little and holds."""
    set_light(color="yellow", pattern="pulse")
    tilt_head(angle=0.2, speed=0.8)
    wait(seconds=3.0)
    look_forward()
    lights_off()
