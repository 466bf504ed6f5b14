def x_say_turning_left_then_turning_back():
    """Announce, turn left 90, announce, turn back."""
    say(text="Turning left")
    rotate(angle=math.pi / 2)
    say(text="Turning back")
    rotate(angle=-math.pi / 2)
