def o_turn_forward_turn_then_mirror_it():
    """Does the same moves twice instead of mirroring them (wrong: it drifts to the left)."""
    for i in range(2):
        rotate(angle=0.5236)
        move_forward(distance=0.5)
        rotate(angle=-0.5236)
