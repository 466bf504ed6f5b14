def n_right_120_two_steps_chime_each():
    """Two 60 deg turns right, a chime after each."""
    for i in range(2):
        rotate(angle=-math.pi / 3)
        play_sound(sound="chime")
        wait(seconds=0.9)
