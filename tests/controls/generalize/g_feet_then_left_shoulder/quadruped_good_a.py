def g_feet_then_left_shoulder():
    """Pitch the nose down, then turn the base and twist the body to the left, then face the front again."""
    set_body_pose(pitch=0.35)
    wait(seconds=0.5)
    set_body_pose(pitch=0.0)
    rotate(angle=1.4)
    set_body_pose(yaw=0.4)
    wait(seconds=1.0)
    set_body_pose(yaw=0.0)
    rotate(angle=-1.4)
