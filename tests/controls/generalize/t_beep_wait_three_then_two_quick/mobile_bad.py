def t_beep_wait_three_then_two_quick():
    """Three beeps evenly, a second apart (wrong spacing)."""
    for i in range(3):
        play_sound(sound="beep")
        wait(seconds=1.0)
