def v_look_up_while_turning_left_ninety():
    """Turns first and only looks up once the turn is done."""
    rotate(angle=math.pi / 2)
    tilt_head(angle=-0.5)
    look_forward()
