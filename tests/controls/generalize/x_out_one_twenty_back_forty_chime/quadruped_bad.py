def x_out_one_twenty_back_forty_chime():
    """Chimes before coming back."""
    walk(distance=1.2)
    play_sound(sound="chime")
    walk(distance=-0.4)
    wait(seconds=0.5)
