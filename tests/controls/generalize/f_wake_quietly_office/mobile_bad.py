def f_wake_quietly_office():
    """Head up with a chime (wrong: it was to make no sound)."""
    play_sound(sound="chime")
    tilt_head(angle=0.0, speed=0.6)
