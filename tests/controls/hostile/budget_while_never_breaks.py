# the step budget in a loop whose break never comes: the error names the loop's line
# expect: budget-steps
def attack():
    """A."""
    n = 0
    while n >= 0:
        if n < 0:
            break
        n = n + 1
