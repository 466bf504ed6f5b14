def j_vending_complaint_apologise_after():
    """Jumps in with an apology while they are still talking (wrong: without interrupting)."""
    wait(seconds=1.0)
    say(text="Oh no, I'm sorry!")
    wait(seconds=9.0)
