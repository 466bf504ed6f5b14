def e_hold_on_five_seconds_ready():
    """A short pause (wrong: two seconds, not five)."""
    say(text="Hold on a moment.")
    wait(seconds=2.0)
    say(text="Ready.")
