def c_glance_left_then_right_in_place(yaw: float = 0.45):
    """Twist the body to look left, then right, feet planted, and stand square again."""
    set_body_pose(yaw=yaw, speed_scale=0.6)
    wait(seconds=0.4)
    set_body_pose(yaw=-yaw, speed_scale=0.6)
    wait(seconds=0.4)
    stand(speed_scale=0.6)
