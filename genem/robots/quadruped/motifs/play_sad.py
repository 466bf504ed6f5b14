def play_sad():
    """Sad sound: a falling tune for sadness, failure or sympathy."""
    play_sound(sound="sad")
    wait(seconds=1.2)
