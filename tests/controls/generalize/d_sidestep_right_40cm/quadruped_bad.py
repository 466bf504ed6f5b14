def d_sidestep_right_40cm(distance: float = 0.4):
    """Strafe 40 cm (wrong: to the left)."""
    translate(forward=0.0, left=distance, speed=0.3)
