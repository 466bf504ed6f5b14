def l_left_90_wait_2_secs_trun_back():
    """Turns to face the point to its left, waits 2 s, then faces its start heading again."""
    face_point(x=0.0, y=2.0, speed=0.7)
    wait(seconds=2.0)
    face_heading(heading=0.0, speed=0.7)
