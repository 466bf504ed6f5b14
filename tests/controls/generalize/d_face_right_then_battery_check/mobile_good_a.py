def d_face_right_then_battery_check(text: str = "Battery check complete."):
    """Turn a quarter to the right, then say the words."""
    rotate(angle=-math.pi / 2, speed=1.0)
    say(text=text)
