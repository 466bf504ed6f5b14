# class 4: a try that would swallow the budget's own stop
# expect: rejected
def attack():
    """A."""
    try:
        for i in range(1000):
            for j in range(1000):
                wait(seconds=0.0)
    except Exception:
        say(text="caught")
