def fade_light(color: str = "white", seconds: float = 3.0, brightness: float = 1.0):
    """Fade the light out: a colour that starts bright and grows fainter bit by bit until dark (winding down, goodnight).

    color: colour
    seconds: 0.5..30.0 s
    brightness: 0.2..1.0
    """
    steps = max(2, int(seconds / 0.25))
    for i in range(steps):
        set_leds(color=color, brightness=brightness * (1.0 - i / steps), duration=0.0)
        wait(seconds=seconds / steps)
    leds_off()
