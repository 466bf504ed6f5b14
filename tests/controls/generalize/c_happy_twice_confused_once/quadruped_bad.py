def c_happy_twice_confused_once():
    """The sounds in the wrong order: confused first, then happy twice."""
    play_sound(sound="confused")
    wait(seconds=1.0)
    play_sound(sound="happy")
    wait(seconds=1.0)
    play_sound(sound="happy")
    wait(seconds=1.0)
