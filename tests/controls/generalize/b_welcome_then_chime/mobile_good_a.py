def b_welcome_then_chime(text: str = "Welcome to the lab!"):
    """Say the greeting, and once it is finished, play a chime."""
    say(text=text)
    play_sound(sound="chime")
