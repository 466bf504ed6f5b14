def wait_for_words(word: str, timeout: float = 20.0):
    """Wait until the person's last words contain word; return them or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and word in p.last_said:
            return p
        wait(seconds=0.1)
    return None

def w_village_post_office_glance_at_shelf():
    """Watches the postmistress; at the line about parcels, turns its head right to the shelf, then back."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is None:
        return
    look_at_person(person=p)
    q = wait_for_words("parcels")
    pan_head(angle=-0.7)
    wait(seconds=1.0)
    if q is not None:
        look_at_person(person=q)
    wait(seconds=6.0)
