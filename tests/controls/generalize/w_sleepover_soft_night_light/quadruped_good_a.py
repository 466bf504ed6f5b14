def w_sleepover_soft_night_light():
    """Stays lying down, glowing a dim pink."""
    set_leds(color="pink", brightness=0.25)
    wait(seconds=5.0)
