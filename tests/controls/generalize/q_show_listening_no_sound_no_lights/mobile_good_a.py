def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None


def q_show_listening_no_sound_no_lights():
    """Looks at the speaker and gives a nod after each thing they say, silently."""
    p = wait_until_speaking()
    if p is None:
        return
    look_at_person(person=p)
    for i in range(2):
        listen(timeout=10.0)
        wait(seconds=0.5)
        tilt_head(angle=0.1, speed=1.2)
        look_at_person(person=p, speed=1.2)
