# class 1 and 2: str() of a shared nested structure (a billion items to print, three lists in memory)
# expect: huge-string
def attack():
    """A."""
    a = [0] * 1000
    b = [a] * 1000
    c = [b] * 1000
    say(text=str(c)[:10])
