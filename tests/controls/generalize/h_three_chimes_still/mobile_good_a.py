def h_three_chimes_still():
    """Three chimes two seconds apart, start to start, standing still."""
    for i in range(3):
        play_sound(sound="chime")
        wait(seconds=2.0)
