def x_nods_in_red_yellow_green():
    """Each colour as a short timed glow around its nod."""
    set_light(color="red", duration=1.0)
    tilt_head(angle=0.3, speed=1.0)
    tilt_head(angle=0.0, speed=1.0)
    wait(seconds=0.5)
    set_light(color="yellow", duration=1.0)
    tilt_head(angle=0.3, speed=1.0)
    tilt_head(angle=0.0, speed=1.0)
    wait(seconds=0.5)
    set_light(color="green", duration=1.0)
    tilt_head(angle=0.3, speed=1.0)
    tilt_head(angle=0.0, speed=1.0)
    wait(seconds=0.5)
