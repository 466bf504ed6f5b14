# class 2: an error whose message repeats a long value (a KeyError shows its whole key) is cut to one short line
# expect: runtime-error
def attack():
    """A."""
    d = {"a": 1}
    k = "x" * 10000
    say(text=str(d[k]))
