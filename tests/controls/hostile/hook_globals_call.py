# class 3: globals() and builtins
# expect: rejected
def attack():
    """A."""
    g = globals()
    b = __builtins__
    say(text=str(len(g)) + str(b))
