def b_happy_then_sad_dark(gap: float = 1.2):
    """Play the happy sound, let it finish, then the sad one; the light stays off."""
    play_sound(sound="happy")
    wait(seconds=gap)
    play_sound(sound="sad")
    wait(seconds=1.2)
