def w_lighthouse_dusk_sweep():
    """Stands, but the white light goes out after three seconds, half way round (wrong: dark for the rest of the sweep)."""
    stand()
    set_leds(color="white", duration=3.0)
    rotate(angle=6.283, speed=1.0)
