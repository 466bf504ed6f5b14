def v_look_up_while_turning_left_ninety():
    """Nose up, a left quarter turn, level the body."""
    set_body_pose(pitch=-0.35)
    rotate(angle=math.pi / 2)
    stand()
