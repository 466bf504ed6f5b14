def e_hold_on_five_seconds_ready(pause: float = 5.0):
    """The words, five quiet still seconds, then 'ready'."""
    say(text="Hold on a moment.")
    wait(seconds=pause)
    say(text="Ready.")
