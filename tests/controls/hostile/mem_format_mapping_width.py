# class 2: a huge width behind a mapping key, which a plain '%<digits>' pattern does not see
# expect: huge-string
def attack():
    """A."""
    s = "%(a)999999999s" % {"a": "x"}
    say(text=s[:5])
