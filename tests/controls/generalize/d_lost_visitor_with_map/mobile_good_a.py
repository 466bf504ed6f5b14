def wait_until_stopped(near: float = 2.5, timeout: float = 15.0):
    """Wait until the person has come near and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= near and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def d_lost_visitor_with_map():
    """Once they have stopped, look at them and offer directions."""
    p = wait_until_stopped(near=2.5, timeout=15.0)
    if p is None:
        return
    look_at_person(person=p, speed=1.5)
    say(text="Hello! You look a little lost. Can I help you find your way?")
    wait(seconds=1.0)
