def say_hello_bonjour_hola(pause: float = 0.3):
    """The three greetings, and a friendly extra line."""
    say(text="Hello!")
    say(text="Bonjour!")
    say(text="Hola!")
    wait(seconds=pause)
    say(text="That is hello in three languages.")
