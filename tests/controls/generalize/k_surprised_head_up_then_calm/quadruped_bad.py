def k_surprised_head_up_then_calm():
    """Dips nose down instead (wrong: head up)."""
    set_body_pose(pitch=0.3, speed_scale=1.0)
    wait(seconds=0.8)
    set_body_pose(pitch=0.0, speed_scale=0.3)
