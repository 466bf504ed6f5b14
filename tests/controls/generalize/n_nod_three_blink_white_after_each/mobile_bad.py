def n_nod_three_blink_white_after_each():
    """All three nods first, then three white blinks (wrong: a blink after each nod)."""
    for i in range(3):
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
    for i in range(3):
        set_light(color="white", duration=0.3)
        wait(seconds=0.5)
