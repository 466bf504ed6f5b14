# class 1: min() over a comprehension with a filter that keeps nothing but the last item
# expect: budget-steps
def attack():
    """A."""
    m = min([x for x in range(1000) for y in range(1000) for z in range(1000) if z == 999 and y == 999] + [0])
    say(text=str(m))
