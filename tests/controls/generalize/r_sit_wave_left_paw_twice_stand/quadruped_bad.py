def r_sit_wave_left_paw_twice_stand():
    """Sits and waves the right paw twice (wrong paw), then stands."""
    sit()
    wave_front_leg(leg="right", times=2)
    stand()
