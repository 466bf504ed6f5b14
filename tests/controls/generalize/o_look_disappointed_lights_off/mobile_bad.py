def o_look_disappointed_lights_off():
    """Hangs its head but adds a dim blue 'sad' glow (wrong: the lights stay off)."""
    set_light(color="blue", brightness=0.2)
    tilt_head(angle=0.5, speed=0.5)
    wait(seconds=2.0)
    tilt_head(angle=0.0, speed=0.5)
    lights_off()
