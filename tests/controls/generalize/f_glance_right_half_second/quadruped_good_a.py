def f_glance_right_half_second():
    """Twist the body right, half a second, back."""
    set_body_pose(yaw=-0.45, speed_scale=0.8)
    wait(seconds=0.5)
    set_body_pose(yaw=0.0, speed_scale=0.8)
