def c_left_45_hold_turn_back_silent(angle: float = 0.785):
    """Turn, hold, turn back (wrong: it holds for five seconds, not two)."""
    rotate(angle=angle, speed=1.0)
    wait(seconds=5.0)
    rotate(angle=-angle, speed=1.0)
