def d_steady_orange_six_seconds(seconds: float = 6.0):
    """Solid orange LEDs that turn themselves off after six seconds."""
    set_leds(color="orange", pattern="solid", duration=seconds)
    wait(seconds=seconds)
