def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None


def m_shy_look_at_teacher_then_away_right():
    """Looks at the teacher, then away to the LEFT (wrong direction: to the right)."""
    p = wait_until_stopped()
    if p is None:
        return
    look_at_person(person=p)
    wait(seconds=1.0)
    pan_head(angle=0.7)
    wait(seconds=2.0)
    look_at_person(person=p)
