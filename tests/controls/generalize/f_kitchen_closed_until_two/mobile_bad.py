def f_kitchen_closed_until_two():
    """Drive out into the room to announce it (wrong: it was not to drive anywhere)."""
    move_forward(distance=1.5)
    say(text="Attention please: the kitchen is closed until two o'clock.")
