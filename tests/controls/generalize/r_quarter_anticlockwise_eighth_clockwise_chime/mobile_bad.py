def r_quarter_anticlockwise_eighth_clockwise_chime():
    """Mixes up the senses: a quarter turn clockwise and an eighth anticlockwise, then a chime."""
    rotate(angle=-1.5708)
    rotate(angle=0.7854)
    play_sound(sound="chime")
    wait(seconds=0.8)
