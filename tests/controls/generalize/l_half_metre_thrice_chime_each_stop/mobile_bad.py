def l_half_metre_thrice_chime_each_stop():
    """Drives the whole 1.5 m and chimes three times at the end (wrong: a chime at each stop)."""
    move_forward(distance=1.5)
    for i in range(3):
        play_sound(sound="chime")
        wait(seconds=0.9)
