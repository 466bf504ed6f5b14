def h_forward_face_left_reverse_half():
    """1.5 m forward, a quarter turn left, then back 0.5 m."""
    move_forward(distance=1.5)
    rotate(angle=math.pi / 2)
    move_forward(distance=-0.5)
