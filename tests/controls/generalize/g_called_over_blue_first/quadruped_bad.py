def g_called_over_blue_first():
    """Flashes blue and sets off, but stops halfway (wrong: it was to go over to them)."""
    listen(timeout=5.0)
    set_leds(color="blue", pattern="blink", duration=1.5)
    wait(seconds=1.5)
    navigate_to(x=1.2, y=0.4)
