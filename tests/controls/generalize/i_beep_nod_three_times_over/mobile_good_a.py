def i_beep_nod_three_times_over():
    """Beep, nod; three times."""
    for i in range(3):
        play_sound(sound="beep")
        wait(seconds=0.3)
        tilt_head(angle=0.35)
        tilt_head(angle=0.0)
