def q_pretend_asleep_five_seconds_lights_off():
    """Sleeps with a dim blue night glow (wrong: the lights stay off)."""
    set_light(color="blue", brightness=0.15)
    tilt_head(angle=0.7, speed=0.5)
    wait(seconds=4.5)
    tilt_head(angle=0.0, speed=0.8)
    lights_off()
