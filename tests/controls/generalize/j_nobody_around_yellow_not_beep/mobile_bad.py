def j_nobody_around_yellow_not_beep():
    """Beeps three times (wrong: rather than beeping, flash yellow)."""
    for i in range(3):
        play_sound(sound="beep")
        wait(seconds=0.6)
