def perk_up(seconds: float = 1.5, color: str = "white"):
    """Perk up: become suddenly alert and interested (head lifts briskly, light brightens, then settles).

    seconds: 0.5..10.0 s
    color: colour
    """
    set_light(color=color, pattern="solid", brightness=1.0, duration=seconds)
    tilt_head(angle=-0.3, speed=3.0)
    wait(seconds=seconds)
    tilt_head(angle=0.0, speed=1.0)
