def v_right_ninety_reverse_forty_face_front_head_still():
    """Right quarter turn, 0.4 m backwards, turn back left; head untouched."""
    rotate(angle=-math.pi / 2)
    move_forward(distance=-0.4)
    rotate(angle=math.pi / 2)
