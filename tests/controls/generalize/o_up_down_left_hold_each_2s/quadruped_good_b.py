def o_up_down_left_hold_each_2s():
    """Faster body moves to the full range, each held about 2 s, back to level between them, then stand."""
    set_body_pose(pitch=-0.35, speed_scale=1.0)
    wait(seconds=1.9)
    set_body_pose(pitch=0.0, speed_scale=1.0)
    set_body_pose(pitch=0.35, speed_scale=1.0)
    wait(seconds=1.9)
    set_body_pose(pitch=0.0, speed_scale=1.0)
    set_body_pose(yaw=0.45, speed_scale=1.0)
    wait(seconds=1.9)
    stand()
