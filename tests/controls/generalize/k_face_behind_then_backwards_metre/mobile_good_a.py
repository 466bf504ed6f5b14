def k_face_behind_then_backwards_metre():
    """Half turn, then back one metre (towards where it first faced)."""
    rotate(angle=math.pi)
    move_forward(distance=-1.0, speed=0.4)
