def r_happy_as_full_right_turn_begins():
    """Sets off turning right, plays the happy sound a moment in, and finishes the circle."""
    rotate(angle=-0.25, speed=0.8)
    play_sound(sound="happy")
    rotate(angle=-6.0331, speed=0.8)
