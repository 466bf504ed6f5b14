def x_out_one_twenty_back_forty_chime():
    """Walk forward 1.2 m, back 0.4 m, chime."""
    walk(distance=1.2)
    walk(distance=-0.4)
    play_sound(sound="chime")
    wait(seconds=1.0)
