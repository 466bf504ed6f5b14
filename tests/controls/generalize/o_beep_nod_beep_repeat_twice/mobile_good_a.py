def o_beep_nod_beep_repeat_twice():
    """Beep, nod, beep, and the whole thing twice in all."""
    for i in range(2):
        play_sound(sound="beep")
        wait(seconds=0.4)
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
        play_sound(sound="beep")
        wait(seconds=0.5)
