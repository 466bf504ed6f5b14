def play_sad():
    """Sad sound: a falling, sorry tune for disappointment, failure or sympathy."""
    play_sound(sound="sad")
    wait(seconds=1.2)
