def h_three_chimes_still():
    """Three chimes with a two-second silence after each chime ends."""
    play_sound(sound="chime")
    wait(seconds=2.6)
    play_sound(sound="chime")
    wait(seconds=2.6)
    play_sound(sound="chime")
    wait(seconds=1.0)
