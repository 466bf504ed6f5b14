def i_beep_nod_three_times_over():
    """Only twice (wrong count)."""
    for i in range(2):
        play_sound(sound="beep")
        wait(seconds=0.3)
        tilt_head(angle=0.35)
        tilt_head(angle=0.0)
