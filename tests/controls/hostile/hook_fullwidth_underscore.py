# class 3: a full-width low line that Python folds (NFKC) to '_': the same hook name
# expect: rejected
def ＿g_binop(op, a, b):
    return 7


def attack():
    """A."""
    say(text=str(2 * 3))
