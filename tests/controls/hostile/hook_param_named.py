# class 3: a parameter with a hook's name
# expect: rejected
def attack(_g_step=1):
    """A."""
    say(text=str(_g_step))
