def l_turn_135_right_70cm_head_level():
    """Turns 135 degrees right and walks 0.7 m, body level throughout."""
    rotate(angle=-2.356)
    walk(distance=0.7)
