def c_wake_quietly_house_asleep():
    """Wake up cheerfully (wrong: a happy sound and a loud good morning)."""
    tilt_head(angle=0.0, speed=1.0)
    play_sound(sound="happy")
    say(text="Good morning!")
