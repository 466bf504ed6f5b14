def h_quarter_right_pause_twice_more():
    """A slow quarter turn right, a two-second hold, then the same turn twice more with a short pause."""
    rotate(angle=-math.pi / 2, speed=0.7)
    wait(seconds=2.0)
    for i in range(2):
        rotate(angle=-math.pi / 2, speed=0.7)
        wait(seconds=0.5)
