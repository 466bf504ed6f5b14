def n_back_30cm_beep_twice():
    """Walks back 30 cm, beeps, walks back another 30 cm, beeps."""
    walk(distance=-0.3)
    play_sound(sound="beep")
    wait(seconds=0.4)
    walk(distance=-0.3)
    play_sound(sound="beep")
    wait(seconds=0.4)
