def c_head_still_turn_right_90():
    """Look 90 degrees to the right (wrong: the head turns, the body does not)."""
    pan_head(angle=-1.5708, speed=1.0)
