def r_sit_wave_left_paw_twice_stand():
    """Sits, pauses, lifts and lowers the left paw twice by hand, pauses, stands slowly."""
    sit(speed_scale=0.5)
    wait(seconds=0.5)
    for i in range(2):
        raise_front_leg(leg="left", height=0.25)
        lower_front_leg(leg="left")
    wait(seconds=0.5)
    stand(speed_scale=0.5)
