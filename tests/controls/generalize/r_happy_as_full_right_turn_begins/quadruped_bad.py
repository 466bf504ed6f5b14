def r_happy_as_full_right_turn_begins():
    """Turns the full circle first and plays the happy sound once it is done (wrong: not as it begins)."""
    rotate(angle=-6.2831)
    play_sound(sound="happy")
    wait(seconds=1.0)
