def q_look_embarrassed_couple_seconds_quiet():
    """A dim pink blush and eyes down at the floor for two seconds, then looks up again."""
    set_light(color="pink", brightness=0.4)
    tilt_head(angle=0.45, speed=1.0)
    wait(seconds=2.0)
    look_forward()
    lights_off()
