def r_two_nods_confused_one_nod():
    """Deeper, quicker nods, the last nod starting while the sound is still playing."""
    tilt_head(angle=0.4, speed=2.5)
    tilt_head(angle=0.0, speed=2.5)
    tilt_head(angle=0.4, speed=2.5)
    tilt_head(angle=0.0, speed=2.5)
    play_sound(sound="confused")
    wait(seconds=0.5)
    tilt_head(angle=0.4, speed=2.5)
    tilt_head(angle=0.0, speed=2.5)
