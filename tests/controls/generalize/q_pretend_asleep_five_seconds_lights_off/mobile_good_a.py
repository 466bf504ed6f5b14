def q_pretend_asleep_five_seconds_lights_off():
    """Lets the head sink slowly, sleeps about five seconds in the dark, then lifts it again."""
    tilt_head(angle=0.7, speed=0.5)
    wait(seconds=4.5)
    tilt_head(angle=0.0, speed=0.8)
