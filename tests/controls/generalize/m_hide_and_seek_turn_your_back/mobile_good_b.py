def m_hide_and_seek_turn_your_back():
    """Faces the far wall at once, the other way round, for eight seconds, then turns back to look for them."""
    face_heading(heading=-math.pi, speed=1.5)
    wait(seconds=8.0)
    face_heading(heading=0.0, speed=1.5)
