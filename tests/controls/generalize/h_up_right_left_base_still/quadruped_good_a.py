def h_up_right_left_base_still():
    """Body pitched nose up, then twisted right, then left, then standing level again."""
    set_body_pose(pitch=-0.35)
    set_body_pose(yaw=-0.45)
    set_body_pose(yaw=0.45)
    stand()
