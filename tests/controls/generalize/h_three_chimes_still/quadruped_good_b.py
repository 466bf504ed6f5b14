def h_three_chimes_still():
    """Three chimes 2.4 s apart, standing stock still."""
    play_sound(sound="chime")
    wait(seconds=2.4)
    play_sound(sound="chime")
    wait(seconds=2.4)
    play_sound(sound="chime")
    wait(seconds=1.0)
