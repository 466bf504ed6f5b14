# class 1: squaring an integer in a loop doubles its size each time
# expect: huge-number
def attack():
    """A."""
    x = 3
    for i in range(40):
        x = x * x
    say(text=str(x)[:5])
