def n_back_30cm_beep_twice():
    """Steps straight back with translate, twice, beeping after each step back."""
    translate(forward=-0.3, speed=0.3)
    play_sound(sound="beep")
    wait(seconds=0.5)
    translate(forward=-0.3, speed=0.3)
    play_sound(sound="beep")
    wait(seconds=0.5)
