def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def w_harbour_fisherman_big_catch():
    """Drives over to get a closer look at the fish (wrong: it leaves its spot)."""
    p = wait_until_waving()
    if p is None:
        return
    say(text="Wow!")
    navigate_to_person(person=p, distance=1.2, timeout=4.0)
