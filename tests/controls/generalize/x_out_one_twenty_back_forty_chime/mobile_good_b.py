def x_out_one_twenty_back_forty_chime():
    """Drive out, turn round, drive 40 cm back, chime."""
    move_forward(distance=1.2, speed=0.4)
    rotate(angle=math.pi)
    move_forward(distance=0.4, speed=0.3)
    play_sound(sound="chime")
    wait(seconds=1.0)
