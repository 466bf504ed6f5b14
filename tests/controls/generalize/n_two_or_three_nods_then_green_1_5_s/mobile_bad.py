def n_two_or_three_nods_then_green_1_5_s():
    """Four nods (wrong: no more than three), then green for 1.5 s."""
    for i in range(4):
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
    set_light(color="green", duration=1.5)
    wait(seconds=1.8)
