def n_back_30cm_beep_twice(step: float = 0.3):
    """A loop: twice over, a slow 0.3 m reverse and then a beep once stopped."""
    for i in range(2):
        move_forward(distance=-step, speed=0.25)
        wait(seconds=0.2)
        play_sound(sound="beep")
        wait(seconds=0.5)
