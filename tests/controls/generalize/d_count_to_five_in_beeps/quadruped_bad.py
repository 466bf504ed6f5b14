def d_count_to_five_in_beeps(gap: float = 0.8):
    """Beeps from one up to five (wrong: range stops at four)."""
    for i in range(1, 5):
        play_sound(sound="beep")
        wait(seconds=gap)
