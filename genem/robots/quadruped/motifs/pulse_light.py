def pulse_light(color: str = "blue", seconds: float = 3.0):
    """Pulse light: slowly breathe the body lights on and off, calm, thinking or busy.

    color: colour
    seconds: 1.0..30.0 s
    """
    set_leds(color=color, pattern="pulse", brightness=1.0, duration=seconds)
    wait(seconds=seconds)
