def r_two_nods_confused_one_nod():
    """Two nods, the confused sound, one more nod."""
    for i in range(2):
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
    play_sound(sound="confused")
    wait(seconds=1.0)
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
