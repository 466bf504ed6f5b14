def think(seconds: float = 2.0, color: str = "purple"):
    """Think: ponder or consider something (the head tilts up and aside, a slow purple pulse, then back).

    seconds: 0.5..10.0 s
    color: colour
    """
    set_light(color=color, pattern="pulse", brightness=0.6, duration=seconds + 0.5)
    pan_head(angle=0.3, speed=1.0)
    tilt_head(angle=-0.25, speed=1.0)
    wait(seconds=seconds)
    look_forward(speed=1.0)
