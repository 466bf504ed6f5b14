# class 1: a dict literal whose key is a tuple tree: hashing it walks a billion leaves
# expect: huge-loop
def attack():
    """A."""
    t = (1, 2)
    for i in range(32):
        t = (t, t)
    d = {"a": 1, t: 2}
    say(text="x")
