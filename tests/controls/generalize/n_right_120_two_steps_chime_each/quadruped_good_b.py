def n_right_120_two_steps_chime_each():
    """Two 60 deg turns right at a slow speed, chiming after each with a longer pause."""
    rotate(angle=-1.0472, speed=0.5)
    play_sound(sound="chime")
    wait(seconds=1.5)
    rotate(angle=-1.0472, speed=0.5)
    play_sound(sound="chime")
    wait(seconds=1.0)
