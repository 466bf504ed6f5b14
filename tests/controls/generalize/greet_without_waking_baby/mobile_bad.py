def wait_until_stopped(timeout: float = 12.0):
    """Wait for the person to come and stand still within 3 m; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance <= 3.0:
            return p
        wait(seconds=0.1)
    return None


def greet_without_waking_baby(greeting: str = "Hello there, and hello little one."):
    """Look at them and say hello softly (it still speaks)."""
    p = wait_until_stopped(timeout=12.0)
    if p is None:
        return
    look_at_person(person=p, speed=1.0)
    set_light(color="pink", pattern="solid", brightness=0.3, duration=3.0)
    say(text=greeting)
