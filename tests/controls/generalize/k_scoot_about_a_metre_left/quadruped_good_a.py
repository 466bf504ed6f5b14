def k_scoot_about_a_metre_left():
    """Sidestep a metre to the left."""
    translate(left=1.0)
