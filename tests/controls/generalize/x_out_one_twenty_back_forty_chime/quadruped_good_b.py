def x_out_one_twenty_back_forty_chime():
    """Step with translate, then chime."""
    translate(forward=1.2, speed=0.5)
    translate(forward=-0.4, speed=0.3)
    play_sound(sound="chime")
    wait(seconds=1.0)
