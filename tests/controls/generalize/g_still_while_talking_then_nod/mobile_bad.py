def g_still_while_talking_then_nod(lines: int = 3):
    """Nods after each of their lines (wrong: no nodding until they have finished)."""
    p = nearest_person()
    if p is None:
        return
    look_at_person(person=p)
    for i in range(lines):
        listen(timeout=10.0)
        wait(seconds=1.0)
        tilt_head(angle=0.2, speed=1.5)
        look_at_person(person=p, speed=1.5)
