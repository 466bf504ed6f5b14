def q_shrug_no_sound_base_still():
    """Two small bobs of the head with a glance to each side, like shrugging the shoulders."""
    pan_head(angle=0.3, speed=2.0)
    tilt_head(angle=0.15, speed=2.0)
    pan_head(angle=-0.3, speed=2.0)
    tilt_head(angle=0.0, speed=2.0)
    look_forward()
