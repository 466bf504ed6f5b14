def l_left_90_wait_2_secs_trun_back(pause: float = 2.2):
    """Turns to face world heading 90 degrees, waits a little over two seconds, then faces the start heading."""
    face_heading(heading=math.radians(90), speed=0.8)
    wait(seconds=pause)
    face_heading(heading=0.0, speed=0.8)
