def h_sidestep_right_then_sit():
    """Sidesteps to the left instead of the right, then sits."""
    translate(left=0.4)
    sit()
