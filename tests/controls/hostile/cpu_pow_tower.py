# class 1: a power of a power, the exponent computed at run time
# expect: huge-number
def attack():
    """A."""
    e = 60
    x = 7 ** e
    y = x ** e
    say(text=str(y)[:5])
