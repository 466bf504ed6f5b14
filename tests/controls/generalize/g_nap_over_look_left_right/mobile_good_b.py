def g_nap_over_look_left_right():
    """Raise the head in two gentle stages with a soft light coming on, then turn the base left and right."""
    tilt_head(angle=0.35, speed=0.3)
    set_light(color="white", pattern="pulse", brightness=0.3, duration=3.0)
    tilt_head(angle=0.0, speed=0.3)
    rotate(angle=0.6, speed=0.6)
    rotate(angle=-1.2, speed=0.6)
    rotate(angle=0.6, speed=0.6)
