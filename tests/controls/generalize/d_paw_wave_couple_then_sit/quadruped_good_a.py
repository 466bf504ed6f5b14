def d_paw_wave_couple_then_sit(times: int = 2):
    """Two waves of the right front paw, then sit."""
    wave_front_leg(leg="right", times=times)
    sit(speed_scale=0.6)
