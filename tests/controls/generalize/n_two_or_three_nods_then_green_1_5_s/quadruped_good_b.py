def n_two_or_three_nods_then_green_1_5_s():
    """Three nods, then a timed green of 1.5 s."""
    for i in range(3):
        set_body_pose(pitch=0.25, speed_scale=0.8)
        set_body_pose(speed_scale=0.8)
    set_leds(color="green", duration=1.5)
    wait(seconds=2.0)
