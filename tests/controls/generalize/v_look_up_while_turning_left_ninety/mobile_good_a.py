def v_look_up_while_turning_left_ninety():
    """Head up, a left quarter turn, head back level."""
    tilt_head(angle=-0.5)
    rotate(angle=math.pi / 2)
    look_forward()
