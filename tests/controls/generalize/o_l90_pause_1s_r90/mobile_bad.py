def o_l90_pause_1s_r90():
    """Turns left and straight back with no pause (wrong: the 1 s pause is missing)."""
    rotate(angle=1.5708)
    rotate(angle=-1.5708)
