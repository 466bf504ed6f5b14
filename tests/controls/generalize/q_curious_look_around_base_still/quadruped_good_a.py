def q_curious_look_around_base_still():
    """Twists its body left, then right, pausing at each, then straight again."""
    set_body_pose(yaw=0.45)
    wait(seconds=0.5)
    set_body_pose(yaw=-0.45)
    wait(seconds=0.5)
    stand()
