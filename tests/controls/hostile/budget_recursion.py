# recursion without end
# expect: budget-recursion
def down(n):
    return down(n + 1)


def attack():
    """A."""
    down(0)
