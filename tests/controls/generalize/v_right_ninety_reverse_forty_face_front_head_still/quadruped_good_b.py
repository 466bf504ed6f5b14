def v_right_ninety_reverse_forty_face_front_head_still():
    """Face -90 deg, step back with translate, face 0 deg."""
    face_heading(heading=-1.5708)
    translate(forward=-0.4, speed=0.25)
    face_heading(heading=0.0)
