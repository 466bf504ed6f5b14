def lights_off_now():
    """Lights off: switch the body lights off at once."""
    leds_off()
