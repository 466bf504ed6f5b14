def k_surprised_head_up_then_calm():
    """The body rears nose up, holds, then settles level."""
    set_body_pose(pitch=-0.3, speed_scale=1.0)
    wait(seconds=0.8)
    set_body_pose(pitch=0.0, speed_scale=0.3)
