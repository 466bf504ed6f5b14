def c_head_still_turn_right_90():
    """Lead the turn with the body (wrong: it twists its body yaw, i.e. its head, first)."""
    set_body_pose(yaw=-0.4, speed_scale=0.6)
    rotate(angle=-math.pi / 2, speed=0.8)
    stand(speed_scale=0.6)
