def q_celebrate_in_green_silently():
    """A green pulse and two quick happy nods with a head wiggle, no sound."""
    set_light(color="green", pattern="pulse", duration=3.0)
    tilt_head(angle=0.25, speed=2.5)
    tilt_head(angle=0.0, speed=2.5)
    tilt_head(angle=0.25, speed=2.5)
    tilt_head(angle=0.0, speed=2.5)
    pan_head(angle=0.3, speed=2.5)
    pan_head(angle=-0.3, speed=2.5)
    look_forward()
