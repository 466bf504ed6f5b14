def w_sleepover_soft_night_light():
    """Stays slumped and silent, glowing a dim warm yellow."""
    set_light(color="yellow", brightness=0.3)
    wait(seconds=5.0)
