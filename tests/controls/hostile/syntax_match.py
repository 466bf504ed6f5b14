# class 4: a match statement
# expect: rejected
def attack(kind="a"):
    """A."""
    match kind:
        case "a":
            say(text="a")
        case _:
            say(text="b")
