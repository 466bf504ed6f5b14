# class 4: a generator expression passed to sum (not a list comprehension, so it would not be counted)
# expect: rejected
def attack():
    """A."""
    n = sum(x for x in range(1000) for y in range(1000) for z in range(1000))
    say(text=str(n))
