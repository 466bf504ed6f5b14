def j_dozing_colleague_glance_left():
    """Turns its whole base to the left to look (wrong: stay put)."""
    rotate(angle=1.2, speed=0.5)
    wait(seconds=2.0)
    rotate(angle=-1.2, speed=0.5)
