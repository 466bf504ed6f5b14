def v_right_ninety_reverse_forty_face_front_head_still():
    """Turns right again at the end instead of back (ends facing backwards)."""
    rotate(angle=-math.pi / 2)
    walk(distance=-0.4)
    rotate(angle=-math.pi / 2)
