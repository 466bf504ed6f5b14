def f_blue_ceiling_two_seconds():
    """Blue on, head up for two seconds, back level, light off."""
    set_light(color="blue")
    tilt_head(angle=-0.5)
    wait(seconds=2.0)
    look_forward()
    lights_off()
