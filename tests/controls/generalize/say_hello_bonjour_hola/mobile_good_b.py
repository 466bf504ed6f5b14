def say_hello_bonjour_hola(words: str = "Hello, bonjour, hola!"):
    """All three greetings in one utterance, with a nod."""
    say(text=words, wait=False)
    tilt_head(angle=0.2, speed=1.0)
    tilt_head(angle=0.0, speed=1.0)
    wait(seconds=1.0)
