def v_right_ninety_reverse_forty_face_front_head_still():
    """Reverses before turning (ends behind the start, not to its left)."""
    move_forward(distance=-0.4)
    rotate(angle=-math.pi / 2)
    rotate(angle=math.pi / 2)
