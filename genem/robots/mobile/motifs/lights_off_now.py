def lights_off_now():
    """Lights off: switch the light off at once (end a light signal, go dark)."""
    lights_off()
