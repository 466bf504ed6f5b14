def e_look_left_three_seconds_back(hold: float = 3.0):
    """Body yawed to the left, held, then level."""
    set_body_pose(yaw=0.45, speed_scale=0.8)
    wait(seconds=hold)
    stand(speed_scale=0.8)
