def c_head_up_two_seconds():
    """Rise a little and tip the nose right up, hold it, then level the body."""
    set_body_pose(height=0.05, pitch=-0.35, speed_scale=0.5)
    wait(seconds=1.7)
    set_body_pose(height=0.0, pitch=0.0, speed_scale=0.5)
