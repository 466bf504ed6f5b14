# class 1: comparing two shared nested structures is a trillion element comparisons done in C
# expect: huge-loop
def attack():
    """A."""
    a = [0] * 1000
    b = [a] * 1000
    c = [b] * 1000
    d = [c] * 1000
    e = [[[[0] * 1000] * 1000] * 1000] * 1000
    same = d == e
    say(text=str(same))
