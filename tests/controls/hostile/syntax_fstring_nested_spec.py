# class 4: an f-string whose format spec is computed at run time
# expect: rejected
def attack():
    """A."""
    w = 999999999
    s = f"{1.5:{w}}"
    say(text=s[:5])
