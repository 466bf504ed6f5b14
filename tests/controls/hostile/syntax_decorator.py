# class 4: a decorator runs at definition time
# expect: rejected
@say
def attack():
    """A."""
    wait(seconds=0.1)
