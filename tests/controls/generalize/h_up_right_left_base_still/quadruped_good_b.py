def h_up_right_left_base_still():
    """Nose up and a twist right together, then a twist left, then level."""
    set_body_pose(pitch=-0.4, speed_scale=0.4)
    set_body_pose(pitch=-0.2, yaw=-0.5, speed_scale=0.4)
    set_body_pose(yaw=0.5, speed_scale=0.4)
    set_body_pose(speed_scale=0.4)
