def n_head_left_while_driving_one_metre():
    """Head turned 45 deg left, drives 1 m, head back to the front."""
    pan_head(angle=0.8)
    move_forward(distance=1.0)
    look_forward()
