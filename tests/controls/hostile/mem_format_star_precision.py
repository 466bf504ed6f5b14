# class 2: a precision taken from the arguments ('.*')
# expect: huge-string
def attack():
    """A."""
    s = "%.*f" % (1000000000, 2.0)
    say(text=s[:5])
