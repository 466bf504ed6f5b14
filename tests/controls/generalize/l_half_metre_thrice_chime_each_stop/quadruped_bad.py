def l_half_metre_thrice_chime_each_stop():
    """A chime as it sets off on each leg instead of when it stops (wrong: each time you stop)."""
    for i in range(3):
        play_sound(sound="chime")
        walk(distance=0.5)
        wait(seconds=0.5)
