def l_left_90_wait_2_secs_trun_back():
    """A quarter turn left, two seconds there, and back."""
    rotate(angle=1.5708)
    wait(seconds=2.0)
    rotate(angle=-1.5708)
