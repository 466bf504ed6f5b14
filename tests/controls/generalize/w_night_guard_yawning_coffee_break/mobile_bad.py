def w_night_guard_yawning_coffee_break():
    """Suggests the break straight away, over their talk (wrong: it should let them finish)."""
    wait(seconds=1.0)
    say(text="You should take a coffee break.")
    wait(seconds=6.0)
