def c_wake_quietly_house_asleep():
    """Stand up and announce it (wrong: a happy sound)."""
    stand(speed_scale=0.6)
    play_sound(sound="happy")
