def l_left_90_wait_2_secs_trun_back():
    """A quarter turn left, two seconds there, and back."""
    rotate(angle=math.pi / 2)
    wait(seconds=2.0)
    rotate(angle=-math.pi / 2)
