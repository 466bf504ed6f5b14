def h_up_right_left_base_still():
    """Looks up with the body, but turns the whole base right and left (wrong: the base was not to move)."""
    set_body_pose(pitch=-0.35)
    stand()
    rotate(angle=-0.6)
    rotate(angle=1.2)
    rotate(angle=-0.6)
