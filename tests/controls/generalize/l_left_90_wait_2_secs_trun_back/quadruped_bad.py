def l_left_90_wait_2_secs_trun_back():
    """Turns right instead of left (wrong direction)."""
    rotate(angle=-1.5708)
    wait(seconds=2.0)
    rotate(angle=1.5708)
