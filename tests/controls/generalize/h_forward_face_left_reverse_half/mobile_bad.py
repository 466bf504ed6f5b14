def h_forward_face_left_reverse_half():
    """Drives forward the half metre after the turn instead of reversing."""
    move_forward(distance=1.5)
    rotate(angle=math.pi / 2)
    move_forward(distance=0.5)
