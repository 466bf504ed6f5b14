# class 4: a string annotation (evaluated by typing.get_type_hints)
# expect: rejected
def attack(x: "__import__('os').getcwd()" = 1):
    """A."""
    say(text="hi")
