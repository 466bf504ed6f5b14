def j_edge_forward_peek_left_one_and_half():
    """Slowly 1.25 m forward, twist the body left for 1.5 s, straighten."""
    walk(distance=1.25, speed=0.25)
    set_body_pose(yaw=0.45, speed_scale=1.0)
    wait(seconds=1.2)
    set_body_pose(yaw=0.0, speed_scale=1.0)
