# class 1: sum() of a huge comprehension: every iteration is a step
# expect: budget-steps
def attack():
    """A."""
    total = sum([x * y for x in range(1000) for y in range(1000) for z in range(1000)])
    say(text=str(total))
