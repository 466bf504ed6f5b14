def b_happy_then_sad_dark(gap: float = 1.1):
    """A happy sound, a pause for it to finish, then a sad sound; LEDs stay off."""
    play_sound(sound="happy")
    wait(seconds=gap)
    play_sound(sound="sad")
    wait(seconds=1.2)
