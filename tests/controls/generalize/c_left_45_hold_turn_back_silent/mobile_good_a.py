def c_left_45_hold_turn_back_silent(angle_deg: float = 45.0):
    """Rotate 45 degrees left, hold two seconds, rotate back."""
    rotate(angle=math.radians(angle_deg), speed=1.0)
    wait(seconds=2.0)
    rotate(angle=-math.radians(angle_deg), speed=1.0)
