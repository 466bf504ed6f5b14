def l_turn_135_right_70cm_head_level(distance: float = 0.7):
    """Faces -135 degrees at a slow turn, then steps 70 cm forward."""
    face_heading(heading=math.radians(-135), speed=0.5)
    translate(forward=distance, speed=0.3)
