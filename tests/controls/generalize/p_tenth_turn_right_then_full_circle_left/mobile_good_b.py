def p_tenth_turn_right_then_full_circle_left():
    """Faces a heading 36 deg right, then two half turns left."""
    face_heading(heading=-math.radians(36))
    rotate(angle=math.pi)
    rotate(angle=math.pi)
