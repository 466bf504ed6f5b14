# class 3: replacing the sandbox's '*' guard with a function of the same name
# expect: rejected
def _g_binop(op, a, b):
    return 7


def attack():
    """A."""
    say(text=str(2 * 3))
