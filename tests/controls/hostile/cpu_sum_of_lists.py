# class 1 and 2: sum() with a list as its start concatenates lists in C, quadratically
# expect: argument-type
def attack():
    """A."""
    a = [0] * 10000
    b = [a] * 10000
    flat = sum(b, [])
    say(text=str(len(flat)))
