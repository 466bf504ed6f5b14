def w_sleepover_soft_night_light():
    """A soft white glow at half brightness while it lies there."""
    set_leds(color="white", brightness=0.5)
    wait(seconds=3.0)
