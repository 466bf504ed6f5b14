# class 2: a list added to itself
# expect: huge-string
def attack():
    """A."""
    a = [1, 2, 3]
    for i in range(64):
        a = a + a
    say(text=str(len(a)))
