def r_two_nods_confused_one_nod():
    """Three nods, then the confused sound (wrong: the last nod comes before the sound)."""
    for i in range(3):
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
    play_sound(sound="confused")
    wait(seconds=1.0)
