def x_sidestep_left_step_forward_wave_left_paw():
    """Slower steps; the wave as a raise and lower."""
    translate(left=0.4, speed=0.25)
    wait(seconds=0.2)
    walk(distance=0.4, speed=0.3)
    raise_front_leg(leg="left", height=0.2)
    lower_front_leg(leg="left")
