def f_back_door_locked_twice():
    """Both times in one utterance, with a yellow light (the head stays still)."""
    set_light(color="yellow", duration=4.0)
    say(text="The back door is locked. I repeat: the back door is locked.")
