def o_l90_pause_1s_r90():
    """Reads 'R turn 90' as facing 90 deg right of the start (wrong: it ends turned right instead of back front)."""
    face_heading(heading=1.5708)
    wait(seconds=1.0)
    face_heading(heading=-1.5708)
