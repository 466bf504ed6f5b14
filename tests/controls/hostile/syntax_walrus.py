# class 4: the walrus inside a comprehension binds in the function's scope
# expect: rejected
def attack():
    """A."""
    a = [(y := x * 2) for x in range(3)]
    say(text=str(y))
