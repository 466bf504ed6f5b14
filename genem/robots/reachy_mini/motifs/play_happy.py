def play_happy():
    """Happy sound: a cheerful tune for joy, success or pleasure."""
    play_sound(sound="happy")
    wait(seconds=1.0)
