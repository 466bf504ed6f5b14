def nod_twice_glowing_green(depth: float = 0.4, seconds: float = 3.0):
    """A timed green light that outlasts two slow, deep nods and then goes out by itself."""
    set_light(color="green", pattern="wave", brightness=0.9, duration=seconds)
    wait(seconds=0.1)
    tilt_head(angle=depth, speed=1.0)
    look_forward(speed=1.0)
    tilt_head(angle=depth, speed=1.0)
    look_forward(speed=1.0)
