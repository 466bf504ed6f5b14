def d_paw_wave_couple_then_sit():
    """Wave a paw with the default count, then sit (wrong: three waves, not a couple)."""
    wave_front_leg(leg="right", times=3)
    sit(speed_scale=0.6)
