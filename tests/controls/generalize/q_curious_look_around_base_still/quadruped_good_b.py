def q_curious_look_around_base_still():
    """Peers down to the left, then up to the right with a lean, then stands square."""
    set_body_pose(yaw=0.4, pitch=0.15)
    set_body_pose(yaw=-0.4, pitch=-0.15, roll=0.15)
    stand()
