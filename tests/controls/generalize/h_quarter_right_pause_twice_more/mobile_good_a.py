def h_quarter_right_pause_twice_more():
    """A quarter turn right, two seconds still, then two more quarter turns right."""
    rotate(angle=-math.pi / 2)
    wait(seconds=2.0)
    rotate(angle=-math.pi / 2)
    rotate(angle=-math.pi / 2)
