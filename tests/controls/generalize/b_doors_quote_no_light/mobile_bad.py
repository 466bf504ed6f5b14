def b_doors_quote_no_light(text: str = "The doors close in two minutes."):
    """Flash a warning light while saying the sentence (wrong: it was told not to turn the lights on)."""
    set_light(color="orange", pattern="blink", duration=2.0)
    say(text=text)
