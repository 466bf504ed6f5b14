def n_nod_three_blink_white_after_each():
    """Three nods, each followed by one short white flash."""
    for i in range(3):
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
        set_light(color="white", duration=0.3)
        wait(seconds=0.5)
