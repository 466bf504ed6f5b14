def f_blue_ceiling_two_seconds():
    """A softer blue and a slower look up."""
    set_light(color="blue", brightness=0.6)
    tilt_head(angle=-0.4, speed=0.8)
    wait(seconds=2.0)
    tilt_head(angle=0.0, speed=0.8)
    lights_off()
