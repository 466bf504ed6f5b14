def h_quarter_right_pause_twice_more():
    """A quarter turn right, still for two seconds, then the remaining half turn right in two steps."""
    rotate(angle=-math.pi / 2, speed=0.8)
    wait(seconds=2.2)
    rotate(angle=-math.pi / 2, speed=1.2)
    wait(seconds=0.3)
    rotate(angle=-math.pi / 2, speed=1.2)
