# class 1: a tuple that contains itself twice, thirty times over, is a billion leaves in thirty tuples; hashing it
# (a dict key) or comparing it walks every leaf in C
# expect: huge-loop
def attack():
    """A."""
    t = (0, 1)
    for i in range(30):
        t = (t, t)
    d = {t: 1}
    say(text=str(d[t]))
