def v_right_ninety_reverse_forty_face_front_head_still():
    """Right quarter turn, walk 0.4 m backwards, turn back left."""
    rotate(angle=-math.pi / 2)
    walk(distance=-0.4)
    rotate(angle=math.pi / 2)
