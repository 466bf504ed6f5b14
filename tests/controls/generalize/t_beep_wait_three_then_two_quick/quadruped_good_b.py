def t_beep_wait_three_then_two_quick():
    """Beep, a slightly longer wait, then two quick beeps."""
    play_sound(sound="beep")
    wait(seconds=3.2)
    for i in range(2):
        play_sound(sound="beep")
        wait(seconds=0.4)
