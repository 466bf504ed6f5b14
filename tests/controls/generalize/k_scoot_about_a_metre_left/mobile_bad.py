def k_scoot_about_a_metre_left():
    """Goes a metre to the right (wrong side)."""
    rotate(angle=-math.pi / 2)
    move_forward(distance=1.0)
    rotate(angle=math.pi / 2)
