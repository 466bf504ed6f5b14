def w_sleepover_soft_night_light():
    """Glows white at full brightness (wrong: not soft)."""
    set_leds(color="white")
    wait(seconds=4.0)
