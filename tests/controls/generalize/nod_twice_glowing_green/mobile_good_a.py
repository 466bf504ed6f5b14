def nod_twice_glowing_green(depth: float = 0.3, speed: float = 1.5):
    """Green light on, two nods, light off."""
    set_light(color="green", pattern="solid", brightness=1.0)
    wait(seconds=0.2)
    for i in range(2):
        tilt_head(angle=depth, speed=speed)
        tilt_head(angle=0.0, speed=speed)
    lights_off()
