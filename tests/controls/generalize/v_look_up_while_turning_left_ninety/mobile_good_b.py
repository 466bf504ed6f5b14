def v_look_up_while_turning_left_ninety():
    """Head fully up, turn to world heading +90 deg slowly, head level again."""
    tilt_head(angle=-0.6, speed=1.0)
    face_heading(heading=1.5708, speed=0.6)
    tilt_head(angle=0.0, speed=1.0)
