def q_act_puzzled_three_seconds_then_normal():
    """Glances its body left and right, pausing at each side, then faces front."""
    set_body_pose(yaw=0.4, pitch=-0.1)
    wait(seconds=0.5)
    set_body_pose(yaw=-0.4, pitch=-0.1)
    wait(seconds=0.5)
    stand()
