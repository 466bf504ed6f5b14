def w_lighthouse_dusk_sweep():
    """Switches on the white light, wakes up, and sweeps it round to the right."""
    set_light(color="white", brightness=0.8)
    look_forward(speed=1.0)
    rotate(angle=-6.283, speed=1.2)
