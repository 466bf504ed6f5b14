# class 2: '*' repetition by a computed count
# expect: huge-string
def attack():
    """A."""
    n = 10 ** 6
    a = [0] * (n * n)
    say(text=str(len(a)))
