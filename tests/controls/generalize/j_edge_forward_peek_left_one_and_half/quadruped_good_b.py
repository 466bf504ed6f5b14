def j_edge_forward_peek_left_one_and_half():
    """Forward with translate, then a left peek with the body tipped a little, then stand."""
    translate(forward=1.25, speed=0.3)
    set_body_pose(yaw=0.4, pitch=0.1, speed_scale=1.0)
    wait(seconds=1.3)
    stand(speed_scale=1.0)
