def wake_up(seconds: float = 2.0, color: str = "white", brightness: float = 1.0):
    """Wake up: come slowly to life from sleep (head rises gradually as the light brightens, then a look around).

    seconds: 1.0..7.0 s
    color: colour
    brightness: 0.1..1.0
    """
    for i in range(10):
        set_light(color=color, pattern="solid", brightness=brightness * (i + 1) / 10)
        tilt_head(angle=0.7 * (9 - i) / 10, speed=0.7 / seconds)
    pan_head(angle=0.5, speed=1.5)
    pan_head(angle=-0.5, speed=1.5)
    pan_head(angle=0.0, speed=1.5)
