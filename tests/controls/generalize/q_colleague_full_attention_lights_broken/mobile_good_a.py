def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None


def q_colleague_full_attention_lights_broken():
    """Looks at them and keeps its eyes on them line after line, silently."""
    p = wait_until_speaking()
    if p is None:
        return
    look_at_person(person=p)
    for i in range(2):
        listen(timeout=10.0)
        look_at_person(person=p)
