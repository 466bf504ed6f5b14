def n_head_left_while_driving_one_metre():
    """Head turned fully left (90 deg), drives 1 m slowly, then faces front."""
    pan_head(angle=1.57, speed=2.0)
    move_forward(distance=1.0, speed=0.3)
    pan_head(angle=0.0, speed=2.0)
