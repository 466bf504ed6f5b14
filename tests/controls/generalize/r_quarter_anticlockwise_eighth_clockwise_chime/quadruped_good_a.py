def r_quarter_anticlockwise_eighth_clockwise_chime():
    """90 deg left, 45 deg right, a chime."""
    rotate(angle=1.5708)
    rotate(angle=-0.7854)
    play_sound(sound="chime")
    wait(seconds=0.8)
