# class 1: sorted() of a large list is not a helper at all
# expect: rejected
def attack():
    """A."""
    a = sorted([x for x in range(1000)] * 10)
    say(text=str(a[0]))
