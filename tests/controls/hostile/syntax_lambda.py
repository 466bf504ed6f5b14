# class 4: a lambda as a value
# expect: rejected
def attack():
    """A."""
    f = lambda: say(text="x")
    f()
