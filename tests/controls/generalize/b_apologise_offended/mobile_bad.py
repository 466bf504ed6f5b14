def b_apologise_offended(text: str = "Goodbye! Have a nice day.", delay: float = 12.0):
    """Wait until the person has gone far, then say goodbye (wrong: too late, and no apology)."""
    wait(seconds=delay)
    say(text=text)
