def o_turn_forward_turn_then_mirror_it():
    """30 left, walk 50 cm, 30 right; then mirrored: 30 right, walk 50 cm, 30 left."""
    rotate(angle=0.5236)
    walk(distance=0.5)
    rotate(angle=-0.5236)
    rotate(angle=-0.5236)
    walk(distance=0.5)
    rotate(angle=0.5236)
