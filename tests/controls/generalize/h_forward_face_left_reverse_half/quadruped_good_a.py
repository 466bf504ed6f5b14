def h_forward_face_left_reverse_half():
    """Walk 1.5 m, turn left a quarter turn, walk back 0.5 m."""
    walk(distance=1.5)
    rotate(angle=math.pi / 2)
    walk(distance=-0.5)
