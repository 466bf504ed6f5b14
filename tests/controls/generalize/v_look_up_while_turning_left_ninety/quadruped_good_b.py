def v_look_up_while_turning_left_ninety():
    """Nose up as far as it goes, turn to heading +90 deg, level with set_body_pose."""
    set_body_pose(pitch=-0.4, speed_scale=0.8)
    face_heading(heading=1.5708, speed=0.7)
    set_body_pose()
