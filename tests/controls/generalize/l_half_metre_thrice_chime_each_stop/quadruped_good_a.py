def l_half_metre_thrice_chime_each_stop():
    """Three half-metre walks, a chime after each."""
    for i in range(3):
        walk(distance=0.5)
        play_sound(sound="chime")
        wait(seconds=0.9)
