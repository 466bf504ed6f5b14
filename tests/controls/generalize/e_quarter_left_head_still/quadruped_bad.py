def e_quarter_left_head_still():
    """Lead with the body yaw, then turn the base (wrong: the body pose moves)."""
    set_body_pose(yaw=0.4)
    rotate(angle=math.pi / 2, speed=0.8)
    stand()
