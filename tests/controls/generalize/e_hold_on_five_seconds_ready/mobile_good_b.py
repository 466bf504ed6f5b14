def e_hold_on_five_seconds_ready():
    """Looking at the listener, the words, a pause counted in halves, then 'ready'."""
    say(text="Hold on a moment, please.")
    for i in range(10):
        wait(seconds=0.5)
    say(text="OK, ready!")
