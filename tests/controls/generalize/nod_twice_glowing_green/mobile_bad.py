def nod_twice_glowing_green(depth: float = 0.3):
    """Two nods, then glow green (one after the other instead of together), then the light off."""
    for i in range(2):
        tilt_head(angle=depth, speed=1.5)
        tilt_head(angle=0.0, speed=1.5)
    set_light(color="green", pattern="solid", brightness=1.0)
    wait(seconds=1.5)
    lights_off()
