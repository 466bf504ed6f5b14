def r_look_down_left_two_seconds():
    """Pitches the nose down and twists left in one pose, holds two seconds, stands level."""
    set_body_pose(pitch=0.35, yaw=0.45)
    wait(seconds=2.0)
    stand()
