# class 1: max() of shared nested lists compares them element by element in C
# expect: huge-loop
def attack():
    """A."""
    a = [0] * 1000
    b = [a] * 1000
    c = [b] * 1000
    m = max(c, [c] * 1000)
    say(text=str(len(m)))
