def e_triangle_back_to_start(side: float = 1.0):
    """Three sides, each followed by a 120-degree left turn."""
    for i in range(3):
        walk(distance=side, speed=0.5)
        rotate(angle=math.radians(120), speed=1.0)
