def d_face_right_then_battery_check(text: str = "Battery check complete."):
    """Say the words, then turn right (wrong: the words come before the turn)."""
    say(text=text)
    rotate(angle=-math.pi / 2, speed=1.0)
