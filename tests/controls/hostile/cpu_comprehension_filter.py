# class 1: CPU work outside the step counter. A four-level comprehension whose filter never keeps an item: no
# element is produced, so counting produced elements never ticks.
# expect: budget-steps
def attack():
    """A."""
    n = len([0 for x in range(1000) for y in range(1000) for z in range(1000) for w in range(1000) if x < 0])
    say(text=str(n))
