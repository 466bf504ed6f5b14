def say_words(text: str = "Hello."):
    """Say words: speak the given text out loud, exactly as written.

    text: text
    """
    say(text=text)
