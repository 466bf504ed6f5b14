def n_head_left_while_driving_one_metre():
    """Body twisted left as far as it goes, walks 1 m, straightens up."""
    set_body_pose(yaw=0.5)
    walk(distance=1.0)
    stand()
