def c_left_45_hold_turn_back_silent(angle: float = 0.785):
    """Rotate 45 degrees (0.785 rad) left, hold, rotate back."""
    rotate(angle=angle, speed=1.0)
    wait(seconds=2.0)
    rotate(angle=-angle, speed=1.0)
