def glow(color: str = "green", seconds: float = 2.0, brightness: float = 0.8):
    """Glow, light up, shine: light the body in one steady colour for a while, to show a mood or state.

    color: colour
    seconds: 0.2..30.0 s
    brightness: 0.1..1.0
    """
    set_leds(color=color, brightness=brightness, duration=seconds)
    wait(seconds=seconds)
