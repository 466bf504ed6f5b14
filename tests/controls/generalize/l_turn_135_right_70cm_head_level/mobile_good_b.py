def l_turn_135_right_70cm_head_level(distance: float = 0.7):
    """Faces the world heading -135 degrees, then drives to the point 0.7 m along it."""
    heading = -3 * math.pi / 4
    face_heading(heading=heading, speed=0.6)
    navigate_to(x=distance * math.cos(heading), y=distance * math.sin(heading), speed=0.3)
