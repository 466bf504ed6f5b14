def x_out_one_twenty_back_forty_chime():
    """Comes back the whole 1.2 m."""
    move_forward(distance=1.2)
    move_forward(distance=-1.2)
    play_sound(sound="chime")
    wait(seconds=1.0)
