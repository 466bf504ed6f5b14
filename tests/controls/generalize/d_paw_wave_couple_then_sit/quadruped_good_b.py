def d_paw_wave_couple_then_sit():
    """Lift the left paw and wave it up and down twice by hand, put it down, and sit."""
    raise_front_leg(leg="left", height=0.3)
    raise_front_leg(leg="left", height=0.12)
    raise_front_leg(leg="left", height=0.3)
    lower_front_leg(leg="left")
    wait(seconds=0.3)
    sit(speed_scale=0.5)
