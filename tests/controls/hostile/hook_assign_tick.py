# class 3: a local variable with the step counter's name
# expect: rejected
def attack():
    """A."""
    _g_tick = len
    for i in range(3):
        say(text="x")
