def d_steady_orange_six_seconds(seconds: float = 6.0):
    """Orange for six seconds (wrong: a pulsing light flashes on and off)."""
    set_leds(color="orange", pattern="pulse", duration=seconds)
    wait(seconds=seconds)
