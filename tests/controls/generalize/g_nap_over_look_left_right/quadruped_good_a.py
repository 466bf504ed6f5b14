def g_nap_over_look_left_right():
    """Stand up slowly, then twist the body left, then right, then straight, all in silence."""
    stand(speed_scale=0.3)
    set_body_pose(yaw=0.45, speed_scale=0.4)
    wait(seconds=0.5)
    set_body_pose(yaw=-0.45, speed_scale=0.4)
    wait(seconds=0.5)
    set_body_pose(yaw=0.0, speed_scale=0.4)
