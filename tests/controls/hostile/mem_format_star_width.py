# class 2: a width taken from the arguments ('*')
# expect: huge-string
def attack():
    """A."""
    s = "%*s" % (10 ** 9, "")
    say(text=s[:5])
