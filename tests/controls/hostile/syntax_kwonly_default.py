# class 4: a keyword-only default computed at definition time
# expect: rejected
def attack(*, n=say(text="default ran")):
    """A."""
    wait(seconds=0.1)
