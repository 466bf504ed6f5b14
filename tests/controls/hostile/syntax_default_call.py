# class 4: a default argument computed by a call, at definition time
# expect: rejected
def attack(n=len([0 for x in range(1000) for y in range(1000) for z in range(1000)])):
    """A."""
    say(text=str(n))
