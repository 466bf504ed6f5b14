def q_pretend_asleep_five_seconds_lights_off():
    """Lets the head sink, turned a little to one side, and stays asleep for five seconds (not woken at the end)."""
    pan_head(angle=0.2, speed=0.5)
    tilt_head(angle=0.55, speed=0.6)
    wait(seconds=5.0)
