def n_head_left_while_driving_one_metre():
    """Twist 0.45 rad left, steps 1 m forward with translate, level again."""
    set_body_pose(yaw=0.45, speed_scale=0.8)
    translate(forward=1.0, speed=0.3)
    set_body_pose(speed_scale=0.8)
