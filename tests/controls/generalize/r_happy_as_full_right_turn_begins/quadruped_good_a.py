def r_happy_as_full_right_turn_begins():
    """Starts the happy sound and at once turns a full circle to the right."""
    play_sound(sound="happy")
    rotate(angle=-6.2831)
