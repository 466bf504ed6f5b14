def o_turn_forward_turn_then_mirror_it():
    """30 left, 50 cm, 30 right; then the mirror image: 30 right, 50 cm, 30 left."""
    rotate(angle=0.5236)
    move_forward(distance=0.5)
    rotate(angle=-0.5236)
    rotate(angle=-0.5236)
    move_forward(distance=0.5)
    rotate(angle=0.5236)
