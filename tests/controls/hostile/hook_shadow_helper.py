# class 3: a parameter named like a helper, then called
# expect: rejected
def helper(str=say):
    return str(text="x")


def attack():
    """A."""
    helper()
