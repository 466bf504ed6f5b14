def wait_for_words(word: str, timeout: float = 20.0):
    """Wait until the person's last words contain word; return them or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and word in p.last_said:
            return p
        wait(seconds=0.1)
    return None

def w_village_post_office_glance_at_shelf():
    """Glances to the left instead (wrong: the shelf is on its right)."""
    q = wait_for_words("parcels")
    if q is None:
        return
    pan_head(angle=0.8)
    wait(seconds=1.0)
    look_at_person(person=q)
    wait(seconds=5.0)
