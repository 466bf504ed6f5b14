def n_back_30cm_beep_twice():
    """Backs 30 cm, beeps, backs another 30 cm, beeps."""
    move_forward(distance=-0.3)
    play_sound(sound="beep")
    wait(seconds=0.4)
    move_forward(distance=-0.3)
    play_sound(sound="beep")
    wait(seconds=0.4)
