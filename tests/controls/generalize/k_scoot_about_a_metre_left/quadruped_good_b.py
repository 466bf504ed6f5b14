def k_scoot_about_a_metre_left():
    """Walk over to the spot 1.1 m to the left."""
    navigate_to(x=0.0, y=1.1, speed=0.5)
