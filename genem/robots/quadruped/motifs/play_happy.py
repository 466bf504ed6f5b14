def play_happy():
    """Happy sound: a cheerful tune for joy, success or a pleased reply."""
    play_sound(sound="happy")
    wait(seconds=1.0)
