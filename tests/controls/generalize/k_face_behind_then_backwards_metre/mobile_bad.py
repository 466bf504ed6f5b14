def k_face_behind_then_backwards_metre():
    """Turns round, then drives forward a metre (wrong: backwards)."""
    rotate(angle=math.pi)
    move_forward(distance=1.0, speed=0.4)
