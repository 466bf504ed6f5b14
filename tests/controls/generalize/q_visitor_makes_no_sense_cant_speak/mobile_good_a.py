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


def q_visitor_makes_no_sense_cant_speak():
    """Looks at them, tilts its head up and aside, and plays the confused sound when they finish."""
    p = wait_until_speaking()
    if p is None:
        return
    look_at_person(person=p)
    wait_until_done(lines=2)
    tilt_head(angle=-0.3, speed=1.0)
    pan_head(angle=0.5, speed=1.0)
    play_sound(sound="confused")
    wait(seconds=1.0)
    look_at_person(person=p)
