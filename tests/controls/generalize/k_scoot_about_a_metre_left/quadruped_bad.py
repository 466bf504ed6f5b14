def k_scoot_about_a_metre_left():
    """Walks a metre forward (wrong: to the left)."""
    walk(distance=1.0)
