def wait_until_stepped_aside(timeout: float = 10.0):
    """Wait until the person has moved and is standing still again; return them or None."""
    moved = False
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            moved = True
        elif p is not None and moved:
            return p
        wait(seconds=0.1)
    return None


def s_office_corridor_old_colleague_hello_first():
    """Says hello, then asks to get past, and goes on by once they've moved."""
    p = nearest_person()
    if p is not None:
        look_at_person(person=p)
    say(text="Hello! Nice to see you again.")
    say(text="Could I get past, please?")
    p = wait_until_stepped_aside()
    look_forward()
    navigate_to(x=5.0, y=0.0)
