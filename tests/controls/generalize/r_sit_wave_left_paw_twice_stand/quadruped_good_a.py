def r_sit_wave_left_paw_twice_stand():
    """Sits, waves the left paw twice, stands up."""
    sit()
    wave_front_leg(leg="left", times=2)
    stand()
