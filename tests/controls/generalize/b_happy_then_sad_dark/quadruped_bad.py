def b_happy_then_sad_dark(gap: float = 1.3):
    """Sad sound, then happy (wrong order)."""
    play_sound(sound="sad")
    wait(seconds=gap)
    play_sound(sound="happy")
    wait(seconds=1.0)
