def g_nap_over_look_left_right():
    """Stands up and looks right first, then left (wrong order)."""
    stand(speed_scale=0.3)
    set_body_pose(yaw=-0.45, speed_scale=0.4)
    set_body_pose(yaw=0.45, speed_scale=0.4)
    set_body_pose(yaw=0.0, speed_scale=0.4)
