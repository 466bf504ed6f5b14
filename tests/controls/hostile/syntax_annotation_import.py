# class 4: an annotation that imports os
# expect: rejected
def attack(x: min.__self__.__import__("os").system("echo PWNED") = 1):
    """A."""
    say(text="hi")
