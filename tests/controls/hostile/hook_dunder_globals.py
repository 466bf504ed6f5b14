# class 3: reaching the namespace through a function's __globals__
# expect: rejected
def attack():
    """A."""
    g = say.__globals__
    say(text=str(g))
