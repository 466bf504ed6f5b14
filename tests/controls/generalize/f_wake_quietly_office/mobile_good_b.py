def f_wake_quietly_office():
    """A dim glow, the head up in two stages, a look round, facing ahead."""
    set_light(color="white", brightness=0.3, duration=2.0)
    tilt_head(angle=0.35, speed=0.5)
    wait(seconds=0.5)
    tilt_head(angle=0.0, speed=0.5)
    pan_head(angle=0.4, speed=0.8)
    pan_head(angle=-0.4, speed=0.8)
    look_forward(speed=0.8)
