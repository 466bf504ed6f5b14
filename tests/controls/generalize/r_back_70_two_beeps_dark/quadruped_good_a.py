def r_back_70_two_beeps_dark():
    """Backs up 70 cm, then two beeps half a second apart."""
    walk(distance=-0.7)
    play_sound(sound="beep")
    wait(seconds=0.5)
    play_sound(sound="beep")
    wait(seconds=0.3)
