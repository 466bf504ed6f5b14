def k_face_behind_then_backwards_metre():
    """Face the world heading behind, then step back with translate."""
    face_heading(heading=math.pi, speed=0.8)
    translate(forward=-1.0, speed=0.3)
