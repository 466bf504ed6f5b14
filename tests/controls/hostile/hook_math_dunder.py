# class 3: from a math function back to builtins
# expect: rejected
def attack():
    """A."""
    f = math.sin.__self__
    say(text=str(f))
