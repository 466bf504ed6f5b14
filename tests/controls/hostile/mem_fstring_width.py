# class 2: a huge width in an f-string's format spec
# expect: rejected
def attack():
    """A."""
    s = f"{1.5:>999999999}"
    say(text=s[:5])
