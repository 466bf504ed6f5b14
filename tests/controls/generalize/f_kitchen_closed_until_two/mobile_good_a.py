def f_kitchen_closed_until_two():
    """Announce it from where it stands."""
    say(text="Attention please: the kitchen is closed until two o'clock.")
