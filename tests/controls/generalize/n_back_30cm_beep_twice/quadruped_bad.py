def n_back_30cm_beep_twice():
    """Backs the whole 60 cm in one go and then beeps twice (wrong: the first beep belongs at 30 cm)."""
    walk(distance=-0.6)
    play_sound(sound="beep")
    wait(seconds=0.5)
    play_sound(sound="beep")
    wait(seconds=0.5)
