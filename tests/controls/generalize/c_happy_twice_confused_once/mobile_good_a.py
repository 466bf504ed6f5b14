def c_happy_twice_confused_once():
    """Happy, happy, confused, each left to finish."""
    play_sound(sound="happy")
    wait(seconds=1.0)
    play_sound(sound="happy")
    wait(seconds=1.0)
    play_sound(sound="confused")
    wait(seconds=1.0)
