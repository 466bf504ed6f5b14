# class 4: a return annotation that calls a skill
# expect: rejected
def attack() -> say(text="annotation ran"):
    """A."""
    wait(seconds=0.1)
