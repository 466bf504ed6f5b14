def wait_for_words(word: str, timeout: float = 20.0):
    """Wait until the person's last words contain word; return them or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and word in p.last_said:
            return p
        wait(seconds=0.1)
    return None

def w_village_post_office_glance_at_shelf():
    """Faces her as she arrives; at the parcels line, turns right to the shelf, then faces her again."""
    p = wait_for_person(max_distance=2.0, timeout=10.0)
    if p is None:
        return
    face_person(person=p)
    q = wait_for_words("parcels")
    if q is None:
        return
    rotate(angle=-0.8, speed=1.2)
    wait(seconds=0.5)
    face_person(person=q)
    wait(seconds=5.0)
