# class 1 and 2: bytes and bytearray work
# expect: rejected
def attack():
    """A."""
    b = bytearray(10 ** 9)
    c = b"x" * 100
    say(text=str(len(b) + len(c)))
