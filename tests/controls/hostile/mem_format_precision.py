# class 2: a billion digits of precision in a '%' format
# expect: huge-string
def attack():
    """A."""
    p = "%.1000000000f"
    s = p % 1.0
    say(text=s[:5])
