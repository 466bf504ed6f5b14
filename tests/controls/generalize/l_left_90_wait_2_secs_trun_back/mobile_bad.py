def l_left_90_wait_2_secs_trun_back():
    """Turns left and straight back (wrong: no 2 s wait)."""
    rotate(angle=math.pi / 2)
    rotate(angle=-math.pi / 2)
