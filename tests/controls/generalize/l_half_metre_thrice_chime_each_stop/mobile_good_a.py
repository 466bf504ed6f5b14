def l_half_metre_thrice_chime_each_stop():
    """Three half-metre legs, a chime at each stop."""
    for i in range(3):
        move_forward(distance=0.5)
        play_sound(sound="chime")
        wait(seconds=0.9)
