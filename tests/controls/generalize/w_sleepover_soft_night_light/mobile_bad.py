def w_sleepover_soft_night_light():
    """Lifts its head to look at the children, then glows (wrong: it gets up)."""
    tilt_head(angle=0.0, speed=0.5)
    set_light(color="yellow", brightness=0.3)
    wait(seconds=3.0)
