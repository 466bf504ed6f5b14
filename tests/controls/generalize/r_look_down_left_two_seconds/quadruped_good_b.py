def r_look_down_left_two_seconds():
    """Twists left, then pitches down too, holds, and straightens at full speed."""
    set_body_pose(yaw=0.5, speed_scale=1.0)
    set_body_pose(yaw=0.5, pitch=0.4, speed_scale=1.0)
    wait(seconds=1.7)
    set_body_pose(speed_scale=1.0)
