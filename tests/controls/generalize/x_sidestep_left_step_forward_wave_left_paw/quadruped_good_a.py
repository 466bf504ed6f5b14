def x_sidestep_left_step_forward_wave_left_paw():
    """Sidestep, step forward, wave the left paw once."""
    translate(left=0.4)
    translate(forward=0.4)
    wave_front_leg(leg="left", times=1)
