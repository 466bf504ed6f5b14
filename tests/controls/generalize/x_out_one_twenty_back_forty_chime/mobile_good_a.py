def x_out_one_twenty_back_forty_chime():
    """Forward 1.2 m, reverse 0.4 m, chime."""
    move_forward(distance=1.2)
    move_forward(distance=-0.4)
    play_sound(sound="chime")
    wait(seconds=1.0)
