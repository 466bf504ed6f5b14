def q_curious_look_around_base_still():
    """Turns its whole base left and right to look around (wrong: the base must stay put)."""
    rotate(angle=0.8)
    rotate(angle=-1.6)
    rotate(angle=0.8)
