def l_turn_135_right_70cm_head_level():
    """Twists its body to look the way it turns, then turns and walks (wrong: head/body stays level)."""
    set_body_pose(yaw=-0.4)
    rotate(angle=-2.356)
    set_body_pose(yaw=0.0)
    walk(distance=0.7)
