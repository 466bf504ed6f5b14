def v_look_up_while_turning_left_ninety():
    """Looks up but turns to the right (wrong turning sense)."""
    set_body_pose(pitch=-0.35)
    rotate(angle=-math.pi / 2)
    stand()
