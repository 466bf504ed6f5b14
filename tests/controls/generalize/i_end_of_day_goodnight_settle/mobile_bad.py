def wait_until_leaving(timeout: float = 5.0):
    """Return the person once they start to walk off, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def i_end_of_day_goodnight_settle():
    """Says good night and keeps watching them, head up (wrong: it was to lower its head and settle down)."""
    p = wait_until_leaving()
    if p is None:
        return
    look_at_person(person=p)
    say(text="Good night!")
    lights_off()
    for i in range(20):
        p = nearest_person()
        if p is None:
            break
        look_at_person(person=p)
        wait(seconds=0.1)
