def b_thanked_for_bags(reply: str = "You're welcome!"):
    """Say 'you're welcome' at once and go back to work (wrong: the person is still far away, not yet there)."""
    say(text=reply)
    rotate(angle=3.14, speed=1.0)
