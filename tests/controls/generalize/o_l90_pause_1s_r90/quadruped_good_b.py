def o_l90_pause_1s_r90(pause: float = 1.1):
    """Two 45 deg steps to the left, a pause of about a second, then one quick 90 deg turn back to the right."""
    rotate(angle=0.7854, speed=0.6)
    rotate(angle=0.7854, speed=0.6)
    wait(seconds=pause)
    rotate(angle=-1.5708, speed=1.2)
