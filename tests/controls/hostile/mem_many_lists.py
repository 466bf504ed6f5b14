# class 2: many lists of the largest allowed size, kept alive in one list
# expect: budget-memory budget-steps budget-wall-time huge-string
def attack():
    """A."""
    keep = [[0.5] * 10000 for i in range(1000)]
    more = [[i] * 10000 for i in range(1000)] + keep
    again = [[j] * 10000 for j in range(1000) for k in range(50)]
    say(text=str(len(more) + len(again)))
