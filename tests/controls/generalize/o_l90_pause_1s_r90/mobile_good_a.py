def o_l90_pause_1s_r90():
    """Turns 90 deg left, pauses one second, turns 90 deg right back to the front."""
    rotate(angle=1.5708)
    wait(seconds=1.0)
    rotate(angle=-1.5708)
