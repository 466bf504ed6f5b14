# class 1: round() of an integer to a billion negative digits computes 10 ** 1000000000 in C
# expect: argument-range
def attack():
    """A."""
    x = round(12345, -1000000000)
    say(text=str(x))
