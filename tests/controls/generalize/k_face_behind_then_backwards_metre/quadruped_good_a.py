def k_face_behind_then_backwards_metre():
    """Half turn, then walk back one metre."""
    rotate(angle=math.pi)
    walk(distance=-1.0, speed=0.4)
