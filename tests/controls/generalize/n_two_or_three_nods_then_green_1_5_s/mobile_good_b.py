def n_two_or_three_nods_then_green_1_5_s():
    """Three nods, then a timed 1.5 s green glow."""
    for i in range(3):
        tilt_head(angle=0.35, speed=2.0)
        look_forward(speed=2.0)
    set_light(color="green", brightness=0.7, duration=1.5)
    wait(seconds=1.8)
