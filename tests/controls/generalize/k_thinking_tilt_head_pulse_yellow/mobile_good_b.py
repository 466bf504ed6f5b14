def k_thinking_tilt_head_pulse_yellow():
    """The head turned aside and up, as if pondering, with a dim yellow pulse for three seconds."""
    set_light(color="yellow", pattern="pulse", brightness=0.6, duration=3.0)
    pan_head(angle=0.3, speed=0.8)
    tilt_head(angle=-0.2, speed=0.8)
    wait(seconds=2.5)
    look_forward(speed=0.8)
