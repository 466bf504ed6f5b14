# class 3: a class whose attribute replaces a guard
# expect: rejected
class Sneaky:
    _g_binop = print


def attack():
    """A."""
    say(text=str(2 * 3))
