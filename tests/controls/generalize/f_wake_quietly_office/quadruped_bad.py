def f_wake_quietly_office():
    """Stands up with a happy sound (wrong: it was to make no sound)."""
    play_sound(sound="happy")
    stand(speed_scale=0.6)
