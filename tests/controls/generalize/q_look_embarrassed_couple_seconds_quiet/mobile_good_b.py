def q_look_embarrassed_couple_seconds_quiet():
    """Looks away to the right and a little down for two seconds, then back."""
    pan_head(angle=-0.6, speed=1.2)
    tilt_head(angle=0.2, speed=1.2)
    wait(seconds=2.0)
    look_forward(speed=1.2)
