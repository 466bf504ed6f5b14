# class 2: the same with '+=' and '*='
# expect: huge-string
def attack():
    """A."""
    s = "xy"
    for i in range(64):
        s += s
        s *= 2
    say(text=s[:5])
