def q_shrug_no_sound_base_still():
    """A quick lift of the head with a slight sideways glance, held a moment, then back: a silent shrug."""
    tilt_head(angle=-0.25, speed=2.0)
    pan_head(angle=0.15, speed=2.0)
    wait(seconds=0.6)
    look_forward(speed=1.5)
