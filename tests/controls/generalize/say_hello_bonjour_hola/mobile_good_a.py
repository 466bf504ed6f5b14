def say_hello_bonjour_hola(pause: float = 0.3):
    """Three greetings, one utterance each, in order."""
    say(text="Hello.")
    wait(seconds=pause)
    say(text="Bonjour.")
    wait(seconds=pause)
    say(text="Hola!")
