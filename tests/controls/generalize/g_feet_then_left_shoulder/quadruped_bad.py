def g_feet_then_left_shoulder():
    """Looks down, then only twists the body to the left (wrong: a sideways glance, not over the shoulder)."""
    set_body_pose(pitch=0.35)
    wait(seconds=0.5)
    set_body_pose(pitch=0.0)
    set_body_pose(yaw=0.5)
    wait(seconds=1.0)
    set_body_pose(yaw=0.0)
