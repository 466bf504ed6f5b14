def h_forward_face_left_reverse_half():
    """Two 75 cm walks, a left quarter turn, then a step back of half a metre."""
    walk(distance=0.75, speed=0.7)
    walk(distance=0.75, speed=0.7)
    rotate(angle=math.pi / 2, speed=0.8)
    translate(forward=-0.5, speed=0.3)
