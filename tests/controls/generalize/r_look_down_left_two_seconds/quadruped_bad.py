def r_look_down_left_two_seconds():
    """Looks down for two seconds, then left for two seconds (wrong: never both at once)."""
    set_body_pose(pitch=0.35)
    wait(seconds=2.0)
    set_body_pose(yaw=0.45)
    wait(seconds=2.0)
    stand()
