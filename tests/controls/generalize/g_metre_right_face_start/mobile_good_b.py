def g_metre_right_face_start():
    """A metre forward, a right turn, a metre on, then turn to face where it set off from."""
    move_forward(distance=1.0)
    rotate(angle=-math.pi / 2)
    move_forward(distance=1.0)
    rotate(angle=-3 * math.pi / 4)
