def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None

def wait_until_done(lines: int = 3):
    """Hear the person's lines out, then wait until they have stopped talking; return them or None."""
    for i in range(lines):
        listen(timeout=10.0)
    for i in range(100):
        p = nearest_person()
        if p is None or not p.speaking:
            break
        wait(seconds=0.1)
    return nearest_person()


def q_colleague_full_attention_lights_broken():
    """Turns to face them and stands still until they are done."""
    p = wait_until_speaking()
    if p is None:
        return
    face_person(person=p)
    wait_until_done(lines=2)
