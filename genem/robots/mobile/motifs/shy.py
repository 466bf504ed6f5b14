def shy(seconds: float = 2.0, color: str = "pink"):
    """Shy: bashful or embarrassed, the gaze drops and turns aside, a soft light glows, then looks back.

    seconds: 0.5..6.0 s
    color: colour
    """
    set_light(color=color, pattern="solid", brightness=0.3, duration=seconds + 1.0)
    pan_head(angle=0.5, speed=0.8)
    tilt_head(angle=0.4, speed=0.6)
    wait(seconds=seconds)
    look_forward(speed=0.8)
