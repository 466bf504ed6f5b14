def r_wait_three_left_60_chime():
    """Waits three seconds, turns 60 deg left, chimes."""
    wait(seconds=3.0)
    rotate(angle=1.0472)
    play_sound(sound="chime")
    wait(seconds=0.8)
