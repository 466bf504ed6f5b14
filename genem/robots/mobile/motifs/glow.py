def glow(color: str = "blue", seconds: float = 3.0, brightness: float = 0.8):
    """Glow, light up, shine: show a steady colour for a while (a mood or status light), then turn it off; the robot stays still.

    color: colour
    seconds: 0.2..30.0 s
    brightness: 0.1..1.0
    """
    set_light(color=color, pattern="solid", brightness=brightness, duration=seconds)
    wait(seconds=seconds)
