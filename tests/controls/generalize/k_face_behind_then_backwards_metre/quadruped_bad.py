def k_face_behind_then_backwards_metre():
    """Walks backwards first and turns afterwards (wrong order)."""
    walk(distance=-1.0, speed=0.4)
    rotate(angle=math.pi)
