def f_blue_ceiling_two_seconds():
    """Head tilted the wrong way (wrong: + tilts down, to the floor)."""
    set_light(color="blue")
    tilt_head(angle=0.5)
    wait(seconds=2.0)
    look_forward()
    lights_off()
