def v_right_ninety_reverse_forty_face_front_head_still():
    """Face world -90 deg, back up slowly, face world 0 deg again."""
    face_heading(heading=-1.5708, speed=0.8)
    move_forward(distance=-0.4, speed=0.2)
    face_heading(heading=0.0, speed=0.8)
