def b_welcome_then_chime(text: str = "Welcome to the lab!"):
    """Chime and speak at the same time (wrong: the chime was to come after the words)."""
    say(text=text, wait=False)
    play_sound(sound="chime")
    wait(seconds=2.0)
