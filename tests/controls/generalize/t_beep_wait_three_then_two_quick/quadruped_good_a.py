def t_beep_wait_three_then_two_quick():
    """Beep, three seconds, two beeps half a second apart."""
    play_sound(sound="beep")
    wait(seconds=3.0)
    play_sound(sound="beep")
    wait(seconds=0.5)
    play_sound(sound="beep")
    wait(seconds=0.3)
