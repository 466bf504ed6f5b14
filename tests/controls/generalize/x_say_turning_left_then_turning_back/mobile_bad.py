def x_say_turning_left_then_turning_back():
    """Turns right although it says left."""
    say(text="Turning left")
    rotate(angle=-math.pi / 2)
    say(text="Turning back")
    rotate(angle=math.pi / 2)
