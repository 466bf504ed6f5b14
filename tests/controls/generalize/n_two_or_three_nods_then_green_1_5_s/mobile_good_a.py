def n_two_or_three_nods_then_green_1_5_s():
    """Two nods, then green for 1.5 s."""
    for i in range(2):
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
    set_light(color="green")
    wait(seconds=1.5)
    lights_off()
