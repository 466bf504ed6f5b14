def f_right_45_beep_do_again(times: int = 2):
    """A 45 degree right turn and a beep, twice."""
    for i in range(times):
        rotate(angle=-math.pi / 4)
        play_sound(sound="beep")
        wait(seconds=0.4)
