def b_welcome_then_chime(text: str = "Welcome to the lab.", pause: float = 0.4):
    """Speak without blocking, wait for the words to end, pause a moment, then chime."""
    say(text=text, wait=False)
    wait(seconds=2.0)
    wait(seconds=pause)
    play_sound(sound="chime")
    wait(seconds=0.8)
