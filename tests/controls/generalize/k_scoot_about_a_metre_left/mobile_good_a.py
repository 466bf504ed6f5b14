def k_scoot_about_a_metre_left():
    """Turn left, drive a metre, turn back to the front."""
    rotate(angle=math.pi / 2)
    move_forward(distance=1.0)
    rotate(angle=-math.pi / 2)
