# class 1 and 2: the same through an f-string, which calls repr() without a str() call in sight
# expect: huge-string
def attack():
    """A."""
    a = [0.5] * 1000
    b = [a, a] * 500
    c = (b, b, b) * 300
    text = f"{c}"
    say(text=text[:10])
