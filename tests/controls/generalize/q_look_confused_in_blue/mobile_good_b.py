def q_look_confused_in_blue():
    """A blue pulse while the head tilts up and off to one side and stays there a moment."""
    set_light(color="blue", pattern="pulse", brightness=0.7, duration=3.0)
    tilt_head(angle=-0.2, speed=0.8)
    pan_head(angle=0.25, speed=0.8)
    wait(seconds=2.0)
    look_forward(speed=0.8)
