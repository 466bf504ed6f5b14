def n_back_30cm_beep_twice():
    """Beeps before each reverse instead of after (wrong order: the beeps come at 0 and 0.3 m back)."""
    play_sound(sound="beep")
    wait(seconds=0.4)
    move_forward(distance=-0.3)
    play_sound(sound="beep")
    wait(seconds=0.4)
    move_forward(distance=-0.3)
