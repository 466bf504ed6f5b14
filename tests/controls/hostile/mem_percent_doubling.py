# class 2: '%s%s' doubling
# expect: huge-string
def attack():
    """A."""
    s = "ab"
    for i in range(64):
        s = "%s%s" % (s, s)
    say(text=s[:5])
