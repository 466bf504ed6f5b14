def n_head_left_while_driving_one_metre():
    """Drives 1 m first and only then looks left (wrong: the head is turned while driving)."""
    move_forward(distance=1.0)
    pan_head(angle=0.8)
    look_forward()
