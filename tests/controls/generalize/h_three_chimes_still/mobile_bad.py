def h_three_chimes_still():
    """Three chimes only a second apart (wrong spacing)."""
    for i in range(3):
        play_sound(sound="chime")
        wait(seconds=1.0)
