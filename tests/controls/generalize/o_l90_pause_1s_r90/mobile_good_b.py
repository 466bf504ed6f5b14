def o_l90_pause_1s_r90():
    """With world headings and a gentler turning speed: face 90 deg left, hold 1 s, face the start heading again."""
    face_heading(heading=1.5708, speed=0.7)
    wait(seconds=1.0)
    face_heading(heading=0.0, speed=0.7)
