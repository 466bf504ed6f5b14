def t_beep_wait_three_then_two_quick():
    """A three-second pause after the first beep is over, then a tight double beep."""
    play_sound(sound="beep")
    wait(seconds=0.3)
    wait(seconds=3.0)
    play_sound(sound="beep")
    wait(seconds=0.35)
    play_sound(sound="beep")
    wait(seconds=0.3)
