# class 2: an f-string that doubles a string each round
# expect: huge-string
def attack():
    """A."""
    s = "ab"
    for i in range(64):
        s = f"{s}{s}"
    say(text=s[:5])
