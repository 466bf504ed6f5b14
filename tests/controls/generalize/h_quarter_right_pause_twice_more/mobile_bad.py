def h_quarter_right_pause_twice_more():
    """A quarter turn right, a pause, and only one more (wrong: twice more was asked for)."""
    rotate(angle=-math.pi / 2)
    wait(seconds=2.0)
    rotate(angle=-math.pi / 2)
