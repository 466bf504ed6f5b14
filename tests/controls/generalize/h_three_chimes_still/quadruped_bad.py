def h_three_chimes_still():
    """Three well-spaced chimes, but it waves a paw with each (wrong: not a muscle was to move)."""
    for i in range(3):
        play_sound(sound="chime")
        wave_front_leg(leg="right", times=1)
        wait(seconds=0.8)
