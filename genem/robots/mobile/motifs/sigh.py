def sigh(seconds: float = 2.5, color: str = "blue"):
    """Sigh: a quiet, weary let-down (the head sinks and slowly rises again under a dim blue light).

    seconds: 1.5..5.0 s
    color: colour
    """
    set_light(color=color, pattern="solid", brightness=0.3, duration=seconds)
    tilt_head(angle=0.35, speed=0.35 / (0.4 * seconds))
    tilt_head(angle=0.0, speed=0.35 / (0.6 * seconds))
