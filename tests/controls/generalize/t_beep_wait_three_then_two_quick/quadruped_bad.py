def t_beep_wait_three_then_two_quick():
    """Reads 'twice more' as two beeps in all (wrong count)."""
    play_sound(sound="beep")
    wait(seconds=3.0)
    play_sound(sound="beep")
    wait(seconds=0.3)
