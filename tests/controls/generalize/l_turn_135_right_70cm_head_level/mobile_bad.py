def l_turn_135_right_70cm_head_level():
    """Turns 135 degrees to the left (wrong direction), then drives 0.7 m."""
    rotate(angle=math.radians(135))
    move_forward(distance=0.7)
