def n_head_left_while_driving_one_metre():
    """Twists to the right (wrong side)."""
    set_body_pose(yaw=-0.5)
    walk(distance=1.0)
    stand()
