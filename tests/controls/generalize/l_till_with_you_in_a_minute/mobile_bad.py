def l_till_with_you_in_a_minute():
    """Says it before anyone has arrived and then goes quiet (wrong: right away once they stop)."""
    say(text="I'll be with you in a minute.")
    wait(seconds=8.0)
