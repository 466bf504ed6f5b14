def i_classroom_wake_dim_pink():
    """A dim pink glow, then the head comes slowly up to level."""
    set_light(color="pink", brightness=0.3)
    tilt_head(angle=0.0, speed=0.4)
    wait(seconds=1.0)
