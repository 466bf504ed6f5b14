def w_lighthouse_dusk_sweep():
    """Stands up, lights white, then turns a full circle."""
    stand()
    set_leds(color="white")
    rotate(angle=6.283, speed=1.0)
