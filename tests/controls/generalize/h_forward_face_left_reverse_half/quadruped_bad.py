def h_forward_face_left_reverse_half():
    """Turns to the right instead of the left, then reverses."""
    walk(distance=1.5)
    rotate(angle=-math.pi / 2)
    walk(distance=-0.5)
