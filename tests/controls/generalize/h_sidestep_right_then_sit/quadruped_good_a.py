def h_sidestep_right_then_sit():
    """Strafe 0.4 m to the right, then sit."""
    translate(left=-0.4)
    sit()
