def q_curious_look_around_base_still():
    """Looks only to the left and then down (wrong: that is no look around)."""
    set_body_pose(yaw=0.45)
    wait(seconds=1.0)
    set_body_pose(pitch=0.2)
    stand()
