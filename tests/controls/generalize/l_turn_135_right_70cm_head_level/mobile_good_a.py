def l_turn_135_right_70cm_head_level():
    """Turns 135 degrees right, drives 0.7 m; the head is never touched."""
    rotate(angle=-math.radians(135))
    move_forward(distance=0.7)
