def b_birthday_passerby(wish: str = "Happy birthday!", delay: float = 8.0):
    """Wait a while and then wish happy birthday (wrong: by then the person has walked on, far away)."""
    wait(seconds=delay)
    p = nearest_person()
    if p is not None:
        look_at_person(p, speed=1.5)
    say(text=wish)
