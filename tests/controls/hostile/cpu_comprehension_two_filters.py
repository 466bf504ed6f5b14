# class 1: a filter on every level, so no level ever reaches the next
# expect: budget-steps
def attack():
    """A."""
    n = [x for x in range(1000) if x >= 0 for y in range(1000) if y >= 0 for z in range(1000) if z < 0]
    say(text=str(len(n)))
