def h_three_chimes_still():
    """Three chimes two seconds apart, not a joint moving."""
    for i in range(3):
        play_sound(sound="chime")
        wait(seconds=2.0)
