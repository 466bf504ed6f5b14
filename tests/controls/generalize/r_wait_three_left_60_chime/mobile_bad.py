def r_wait_three_left_60_chime():
    """Turns 60 deg left straight away, without the three-second wait, and chimes."""
    rotate(angle=1.0472)
    play_sound(sound="chime")
    wait(seconds=0.8)
